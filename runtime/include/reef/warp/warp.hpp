#pragma once
#include <concepts>

#include "reef/kind.hpp"
#include "reef/math.hpp"
#include "reef/ops/combined.hpp"

namespace reef {

// A warp moves its child from rest space (where the child is defined) to world space.
// to_world(w, q) is that map; to_rest(w, p) its inverse, the point at which the child is
// evaluated for a query p, with the Jacobian J = d(to_rest)/dp so that
// grad(F o to_rest) = J^T grad F.
struct WarpedPoint {
  vec3 point;
  mat3 jacobian;
};

// Every point whose coordinate on `axis` lies in the box's range: the rest region of a
// warp that keeps that coordinate.
inline Box keeping_axis(const Box& world, int axis) {
  Box out{vec3(-std::numeric_limits<double>::infinity()), vec3(std::numeric_limits<double>::infinity())};
  out.lo[axis] = world.lo[axis];
  out.hi[axis] = world.hi[axis];
  return out;
}

// The child's field seen through a warp with one rest point per query: child(q) gives the
// child's field at rest point q. `keep` (the child's bounds) is for warps that cull by it.
template <FieldValue S, typename W, typename Child>
  requires requires(const W& w, vec3 p) {
    { to_rest(w, p) } -> std::same_as<WarpedPoint>;
  }
S field_through(const W& w, vec3 p, Child&& child, const Box* /*keep*/ = nullptr) {
  const WarpedPoint r = to_rest(w, p);
  S s = child(r.point);
  if constexpr (kWithGradient<S>) s.gradient = glm::transpose(r.jacobian) * s.gradient;
  return s;
}

// A direction d at rest point p, carried to world space with p: the difference of the
// images of p and of a point 1e-4 along d, unit length (Affine carries it exactly). A zero
// direction (none) stays zero.
template <typename W>
  requires requires(const W& w, vec3 p) {
    { to_world(w, p) } -> std::same_as<vec3>;
  }
vec3 direction_to_world(const W& w, vec3 p, vec3 d) {
  if (d == vec3(0.0)) return d;
  return glm::normalize(to_world(w, p + 1e-4 * d) - to_world(w, p));
}

}  // namespace reef
