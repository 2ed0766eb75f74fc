#pragma once
#include "reef/field/skeletal.hpp"

namespace reef {

// A rounded slab: the skeleton is a filled disk of radius disk_radius.
struct Disk {
  static constexpr KindInfo info{"disk", 5, KindRole::primitive};
  static constexpr std::string_view description =
      "A rounded slab: the skeleton is a filled disk.";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "centre", .type = ParamType::vector, .description = "Centre of the disk.", .fallback = ParamDefault::of(0, 0, 0)},
      Param{.key = "normal", .type = ParamType::vector, .description = "Axis of the disk.", .fallback = ParamDefault::of(0, 1, 0)},
      Param{.key = "radius", .type = ParamType::number, .description = "Visible radius of the slab.", .low = ParamLimit{0, true}, .high = ParamLimit{1000}, .required = true},
      Param{.key = "thickness", .type = ParamType::number, .description = "Visible thickness of the slab.", .low = ParamLimit{0, true}, .high = ParamLimit{1000}, .required = true},
      kernel_param,
  });
  vec3 centre{0.0};
  vec3 normal{0.0, 1.0, 0.0};
  double disk_radius = 1.0;
  SkeletalShape shape;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Disk build(std::type_identity<Disk>, ParamReader& in);

FieldSample sample(const Disk& prim, vec3 p);
double value(const Disk& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Disk& prim);
void sizing_hint(const Disk& prim, std::vector<SizingPiece>& out);
void write_params(const Disk& prim, ParamWriter& out);

}  // namespace reef
