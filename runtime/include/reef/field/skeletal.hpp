#pragma once
// The field of a skeleton: F = K(d^2 / R^2) with d the distance to its closest point.
#include "reef/field/kernel.hpp"
#include "reef/kind.hpp"
#include "reef/math.hpp"

namespace reef {

// Common to every skeletal primitive. Sizes are surface radii: the support is derived.
struct SkeletalShape {
  Kernel kernel = Kernel::wyvill;
  double radius = 1.0;  // distance from the skeleton to the surface F = 0.5
  double support() const { return support_for_surface_radius(kernel, radius); }
};

// Field and gradient from the closest skeleton point q of p.
FieldSample skeletal_sample(Kernel kernel, double support, vec3 p, vec3 q);
// The same field without its gradient.
double skeletal_value(Kernel kernel, double support, vec3 p, vec3 q);
// Where p lies along the axis a-b, from 0 at a to 1 at b (clamped): the coordinate of a
// banded colour pattern on a primitive with an axis (its axis_parameter).
double along_axis(vec3 a, vec3 b, vec3 p);
// The spec's kernel with a surface radius.
inline SkeletalShape read_shape(ParamReader& in, double radius) { return {read_kernel(in), radius}; }
// The dump's `shape` object.
void write_shape(const SkeletalShape& shape, ParamWriter& out);
// One sizing piece: the skeleton's box grown to the surface.
void skeletal_sizing(const Box& skeleton, const SkeletalShape& shape, std::vector<SizingPiece>& out);

}  // namespace reef
