#pragma once
#include "reef/field/skeletal.hpp"

namespace reef {

// A capsule: the skeleton is the line segment a-b.
struct Segment {
  static constexpr KindInfo info{"segment", 2, KindRole::primitive};
  static constexpr std::string_view description =
      "A capsule around a line segment (the paper's line primitive).";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "a", .type = ParamType::vector, .description = "First end of the skeleton segment.", .required = true},
      Param{.key = "b", .type = ParamType::vector, .description = "Second end of the skeleton segment.", .required = true},
      Param{.key = "radius", .type = ParamType::number, .description = "Surface radius.", .low = ParamLimit{0, true}, .high = ParamLimit{1000}, .required = true},
      kernel_param,
  });
  vec3 a{0.0};
  vec3 b{0.0, 1.0, 0.0};
  SkeletalShape shape;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Segment build(std::type_identity<Segment>, ParamReader& in);

FieldSample sample(const Segment& prim, vec3 p);
double value(const Segment& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Segment& prim);
double axis_parameter(const Segment& prim, vec3 p);  // 0 at one end of the axis, 1 at the other
void sizing_hint(const Segment& prim, std::vector<SizingPiece>& out);
void write_params(const Segment& prim, ParamWriter& out);

}  // namespace reef
