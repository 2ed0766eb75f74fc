#pragma once
#include "reef/field/skeletal.hpp"

namespace reef {

// A sphere: the skeleton is one point.
struct Point {
  static constexpr KindInfo info{"point", 1, KindRole::primitive};
  static constexpr std::string_view description =
      "A sphere around a skeleton point.";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "centre", .type = ParamType::vector, .description = "The skeleton point.", .fallback = ParamDefault::of(0, 0, 0)},
      Param{.key = "radius", .type = ParamType::number, .description = "Surface radius: distance from the skeleton to the surface.", .low = ParamLimit{0, true}, .high = ParamLimit{1000}, .required = true},
      kernel_param,
  });
  vec3 centre{0.0};
  SkeletalShape shape;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Point build(std::type_identity<Point>, ParamReader& in);

FieldSample sample(const Point& prim, vec3 p);
double value(const Point& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Point& prim);
void sizing_hint(const Point& prim, std::vector<SizingPiece>& out);
void write_params(const Point& prim, ParamWriter& out);

}  // namespace reef
