#pragma once
#include "reef/field/kernel.hpp"
#include "reef/kind.hpp"
#include "reef/math.hpp"

namespace reef {

// A tapered segment in the offset form of a round cone: the field is the kernel of the
// signed distance to the hull of two end spheres, so the blend band has the same width
// along the whole length (a scaled kernel would shrink it towards the thin end).
struct Cone {
  static constexpr KindInfo info{"cone", 3, KindRole::primitive};
  static constexpr std::string_view description =
      "A tapered segment: the offset of a round cone, so the blend band is uniform along it.";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "a", .type = ParamType::vector, .description = "Wide end of the skeleton.", .required = true},
      Param{.key = "b", .type = ParamType::vector, .description = "Narrow end of the skeleton.", .required = true},
      Param{.key = "radius_a", .type = ParamType::number, .description = "Surface radius at a.", .low = ParamLimit{0, true}, .high = ParamLimit{1000}, .required = true},
      Param{.key = "radius_b", .type = ParamType::number, .description = "Surface radius at b.", .low = ParamLimit{0, true}, .high = ParamLimit{1000}, .required = true},
      Param{.key = "support", .type = ParamType::number, .description = "Kernel support radius R; 0 derives it from the larger radius.", .low = ParamLimit{0}, .high = ParamLimit{1000}, .fallback = ParamDefault::of(0.0)},
      kernel_param,
  });
  vec3 a{0.0};
  vec3 b{0.0, 1.0, 0.0};
  double radius_a = 0.2;  // surface radius at a
  double radius_b = 0.1;  // surface radius at b
  Kernel kernel = Kernel::wyvill;
  double support = 0.0;  // kernel support R; 0 means max radius / iso fraction
  double effective_support() const;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Cone build(std::type_identity<Cone>, ParamReader& in);

// Signed distance to the round cone and its gradient (unit outward direction).
struct Distance {
  double value;
  vec3 gradient;
};
Distance round_cone_distance(const Cone& prim, vec3 p);

FieldSample sample(const Cone& prim, vec3 p);
double value(const Cone& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Cone& prim);
double axis_parameter(const Cone& prim, vec3 p);  // 0 at one end of the axis, 1 at the other
void sizing_hint(const Cone& prim, std::vector<SizingPiece>& out);
void write_params(const Cone& prim, ParamWriter& out);

}  // namespace reef
