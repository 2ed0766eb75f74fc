#pragma once
#include "reef/warp/warp.hpp"

namespace reef {

// Taper along y: the visible cross-section is scaled by s(y) = 1 + rate * y, s > 0.
struct Taper {
  double rate = 0.0;
  double scale_at(double y) const { return 1.0 + rate * y; }
};

WarpedPoint warp(const Taper& w, vec3 p);
vec3 deform(const Taper& w, vec3 p);
Box deform_bounds(const Taper& w, const Box& child);

}  // namespace reef
