#pragma once
#include <array>

#include "reef/warp/warp.hpp"

namespace reef {

// Barr's bend of the y axis towards +z: rate k (radians per unit length), centre y0,
// applied over [ymin, ymax]; outside the range the shape continues rigidly.
struct Bend {
  double rate = 0.0;
  double centre = 0.0;
  double range_min = 0.0;
  double range_max = 1.0;
  // Total bend angle in radians.
  double angle() const { return rate * (range_max - range_min); }
};

WarpedPoint warp(const Bend& w, vec3 p);   // the inverse bend: bent space -> rest space
vec3 unbend(const Bend& w, vec3 p);        // the same point without the Jacobian
mat3 inverse_jacobian(const Bend& w, vec3 rest);  // d(unbend)/dp, given the rest point
// Every rest point that the bend carries to p: more than one where a large bend brings a
// part of the shape round onto another, whose field is then the largest of theirs.
int bend_preimages(const Bend& w, vec3 p, std::array<vec3, 4>& out);

// The turn at each end of the range, worked out once per bend for the hot loop.
struct BendEnds {
  double cos_min = 1, sin_min = 0, cos_max = 1, sin_max = 0;
};
BendEnds bend_ends(const Bend& w);
// With `keep`, only the preimages inside it (the child's bounds: the rest are culled),
// and no angle (an atan2) worked out where none of the arc's can be inside.
int bend_preimages(const Bend& w, const BendEnds& ends, vec3 p, std::array<vec3, 4>& out, const Box* keep = nullptr);
vec3 deform(const Bend& w, vec3 p);        // Barr's forward bend: rest space -> bent space
Box deform_bounds(const Bend& w, const Box& child);

}  // namespace reef
