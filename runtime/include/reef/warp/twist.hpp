#pragma once
#include "reef/warp/warp.hpp"

namespace reef {

// Twist about the y axis: the shape turns by rate * y radians.
struct Twist {
  static constexpr KindInfo info{"twist", 66, KindRole::warp};
  double rate = 0.0;
};

WarpedPoint to_rest(const Twist& w, vec3 p);
vec3 to_world(const Twist& w, vec3 p);
Box world_bounds(const Twist& w, const Box& child);
// A box holding every rest point that the twist carries into the world box: it keeps y.
Box rest_region(const Twist& w, const Box& world);
// The least factor by which to_world scales lengths (for the mesher's sizing).
double length_scale(const Twist& w);
void write_params(const Twist& w, ParamWriter& out);

}  // namespace reef
