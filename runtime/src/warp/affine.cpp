#include "reef/warp/affine.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <limits>

namespace reef {

Affine Affine::from_matrix(const mat4& m) { return {m, glm::inverse(m)}; }

Affine Affine::compose(vec3 translate, vec3 rotate_degrees_xyz, vec3 scale) {
  // Scale first, then rotate about x, y, z in that order, then translate.
  mat4 m = glm::translate(mat4(1.0), translate);
  m = glm::rotate(m, glm::radians(rotate_degrees_xyz.z), vec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotate_degrees_xyz.y), vec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotate_degrees_xyz.x), vec3(1, 0, 0));
  m = glm::scale(m, scale);
  return from_matrix(m);
}

// An affine map keeps convex hulls: the box of the turned corners, a hair larger for rounding.
Box rest_region(const Affine& w, const Box& world) {
  Box local;
  for (const vec3& c : world.corners()) local.expand(to_rest(w, c).point);
  return local.grown(1e-9 * (1.0 + local.diagonal()));
}

Box world_bounds(const Affine& w, const Box& child) {
  if (child.empty()) return child;
  Box out;
  for (const vec3& c : child.corners()) out.expand(to_world(w, c));
  return out;
}

double jacobian_bound(const Affine& w) {
  // Frobenius norm bounds the spectral norm of the inverse's linear part.
  const mat3 j(w.inverse);
  double s = 0.0;
  for (int c = 0; c < 3; ++c) s += glm::dot(j[c], j[c]);
  return std::sqrt(s);
}

double length_scale(const Affine& w) {
  const mat3 m(w.forward);
  double smallest = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 3; ++c) smallest = std::min(smallest, glm::length(m[c]));
  return smallest;
}

void write_params(const Affine& w, ParamWriter& out) { out.matrix_rows("matrix", w.forward); }

}  // namespace reef
