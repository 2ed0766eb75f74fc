#pragma once
#include "reef/warp/warp.hpp"

namespace reef {

// Twist about the y axis: the shape turns by rate * y radians.
struct Twist {
  static constexpr KindInfo info{"twist", 66, KindRole::warp};
  static constexpr std::string_view description =
      "Twist about the y axis.";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "rate", .type = ParamType::number, .description = "Degrees of turn per unit of height.", .low = ParamLimit{-3600}, .high = ParamLimit{3600}, .required = true},
  });
  double rate = 0.0;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Twist build(std::type_identity<Twist>, ParamReader& in);
// Whether the warp stays invertible over its child's bounds; reports through `in` when not.
void check_child(const Twist& w, const Box& child, ParamReader& in);

WarpedPoint to_rest(const Twist& w, vec3 p);
vec3 to_world(const Twist& w, vec3 p);
Box world_bounds(const Twist& w, const Box& child);
// A box holding every rest point that the twist carries into the world box: it keeps y.
Box rest_region(const Twist& w, const Box& world);
// The least factor by which to_world scales lengths (for the mesher's sizing).
double length_scale(const Twist& w);
void write_params(const Twist& w, ParamWriter& out);

}  // namespace reef
