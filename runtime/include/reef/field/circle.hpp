#pragma once
#include "reef/field/skeletal.hpp"

namespace reef {

// A torus: the skeleton is a circle of radius ring_radius around centre, in the plane
// perpendicular to normal.
struct Circle {
  static constexpr KindInfo info{"circle", 4, KindRole::primitive};
  static constexpr std::string_view description =
      "A torus: the skeleton is a circle.";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "centre", .type = ParamType::vector, .description = "Centre of the circle.", .fallback = ParamDefault::of(0, 0, 0)},
      Param{.key = "normal", .type = ParamType::vector, .description = "Axis of the circle.", .fallback = ParamDefault::of(0, 1, 0)},
      Param{.key = "ring_radius", .type = ParamType::number, .description = "Radius of the skeleton circle.", .low = ParamLimit{0, true}, .high = ParamLimit{1000}, .required = true},
      Param{.key = "radius", .type = ParamType::number, .description = "Surface radius of the tube.", .low = ParamLimit{0, true}, .high = ParamLimit{1000}, .required = true},
      kernel_param,
  });
  vec3 centre{0.0};
  vec3 normal{0.0, 1.0, 0.0};
  double ring_radius = 1.0;
  SkeletalShape shape;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Circle build(std::type_identity<Circle>, ParamReader& in);

FieldSample sample(const Circle& prim, vec3 p);
double value(const Circle& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Circle& prim);
void sizing_hint(const Circle& prim, std::vector<SizingPiece>& out);
void write_params(const Circle& prim, ParamWriter& out);

}  // namespace reef
