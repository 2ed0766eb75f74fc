#include "reef/field/circle.hpp"

#include <cmath>

namespace reef {

FieldSample sample(const Circle& prim, vec3 p) {
  const vec3 n = glm::normalize(prim.normal);
  const vec3 rel = p - prim.centre;
  const vec3 v = rel - glm::dot(rel, n) * n;
  const double len = glm::length(v);
  const double support = prim.shape.support();
  if (len > 1e-300) return skeletal_sample(prim.shape.kernel, support, p, prim.centre + (prim.ring_radius / len) * v);
  // On the axis every circle point is closest; the gradient of d^2 points along the axis.
  const double inv_r2 = 1.0 / (support * support);
  const KernelValue k = kernel_at(prim.shape.kernel, (prim.ring_radius * prim.ring_radius + glm::dot(rel, rel)) * inv_r2);
  return {k.value, (2.0 * k.derivative * inv_r2 * glm::dot(rel, n)) * n};
}

double value(const Circle& prim, vec3 p) {
  const vec3 n = glm::normalize(prim.normal);
  const vec3 rel = p - prim.centre;
  const vec3 v = rel - glm::dot(rel, n) * n;
  const double len = glm::length(v);
  const double support = prim.shape.support();
  if (len > 1e-300) return skeletal_value(prim.shape.kernel, support, p, prim.centre + (prim.ring_radius / len) * v);
  const double inv_r2 = 1.0 / (support * support);
  return kernel_value(prim.shape.kernel, (prim.ring_radius * prim.ring_radius + glm::dot(rel, rel)) * inv_r2);
}

Box bounds(const Circle& prim) {
  const vec3 n = glm::normalize(prim.normal);
  // Extent of a circle along each axis: rho * sqrt(1 - n_i^2).
  const vec3 ext = prim.ring_radius * glm::sqrt(glm::max(vec3(0.0), vec3(1.0) - n * n));
  return Box{prim.centre - ext, prim.centre + ext}.grown(prim.shape.support());
}

}  // namespace reef
