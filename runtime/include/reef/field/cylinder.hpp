#pragma once
#include "reef/field/skeletal.hpp"

namespace reef {

// A rounded cylinder: the skeleton is a solid cylinder (base, unit axis, skeleton radius,
// height); the surface lies shape.radius outside it.
struct Cylinder {
  static constexpr KindInfo info{"cylinder", 6, KindRole::primitive};
  static constexpr std::string_view description =
      "A rounded cylinder.";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "base", .type = ParamType::vector, .description = "Centre of the bottom face.", .fallback = ParamDefault::of(0, 0, 0)},
      Param{.key = "axis", .type = ParamType::vector, .description = "Direction from bottom to top.", .fallback = ParamDefault::of(0, 1, 0)},
      Param{.key = "height", .type = ParamType::number, .description = "Visible height.", .low = ParamLimit{0, true}, .high = ParamLimit{1000}, .required = true},
      Param{.key = "radius", .type = ParamType::number, .description = "Visible radius.", .low = ParamLimit{0, true}, .high = ParamLimit{1000}, .required = true},
      Param{.key = "rounding", .type = ParamType::number, .description = "Radius of the rounded edges: the distance from the skeleton to the surface.", .low = ParamLimit{0, true}, .high = ParamLimit{1000}, .required = true},
      kernel_param,
  });
  vec3 base{0.0};
  vec3 axis{0.0, 1.0, 0.0};
  double skeleton_radius = 1.0;
  double height = 1.0;
  SkeletalShape shape;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Cylinder build(std::type_identity<Cylinder>, ParamReader& in);

FieldSample sample(const Cylinder& prim, vec3 p);
double value(const Cylinder& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Cylinder& prim);
double axis_parameter(const Cylinder& prim, vec3 p);  // 0 at one end of the axis, 1 at the other
void sizing_hint(const Cylinder& prim, std::vector<SizingPiece>& out);
void write_params(const Cylinder& prim, ParamWriter& out);

}  // namespace reef
