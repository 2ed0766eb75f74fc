#pragma once
#include "reef/warp/warp.hpp"

namespace reef {

// Twist about the y axis: the shape turns by rate * y radians.
struct Twist {
  double rate = 0.0;
};

WarpedPoint warp(const Twist& w, vec3 p);
vec3 deform(const Twist& w, vec3 p);
Box deform_bounds(const Twist& w, const Box& child);

}  // namespace reef
