#pragma once
#include "reef/warp/warp.hpp"

namespace reef {

// Moves its child by the matrix `forward` (translate, rotate, scale).
struct Affine {
  mat4 forward{1.0};
  mat4 inverse{1.0};  // kept beside forward so evaluation never inverts

  static Affine from_matrix(const mat4& m);
  static Affine compose(vec3 translate, vec3 rotate_degrees_xyz, vec3 scale);
};

WarpedPoint warp(const Affine& w, vec3 p);
vec3 deform(const Affine& w, vec3 p);  // forward map, the inverse of warp
Box deform_bounds(const Affine& w, const Box& child);
double jacobian_bound(const Affine& w);

}  // namespace reef
