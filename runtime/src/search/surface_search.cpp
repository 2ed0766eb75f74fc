#include "reef/search/surface_search.hpp"

#include <cmath>

namespace reef {

SurfacePoint frame_at(vec3 point, vec3 normal, vec3 reference_axis) {
  vec3 t = reference_axis - glm::dot(reference_axis, normal) * normal;
  if (glm::length(t) < 1e-9) {
    const vec3 other = std::abs(normal.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 0, 1);
    t = other - glm::dot(other, normal) * normal;
  }
  t = glm::normalize(t);
  return {point, normal, t, glm::cross(normal, t), 0};
}

std::optional<SurfacePoint> find_surface(const FieldFunction& field, vec3 start, const SurfaceSearchSettings& s) {
  int evals = 0;
  auto eval = [&](vec3 p) {
    ++evals;
    return field(p);
  };
  const FieldSample first = eval(start);
  const double g0 = first.value - kIso;
  vec3 dir = glm::length(first.gradient) > 1e-12 ? -glm::normalize(first.gradient) : glm::normalize(s.fallback_direction);
  // Outward when inside, inward when outside.
  if (g0 < 0) dir = -dir;
  vec3 a = start, b = start;
  double ga = g0;
  bool bracketed = std::abs(g0) < s.tolerance;
  for (int i = 0; i < s.max_steps && !bracketed; ++i) {
    b = a + s.step * dir;
    const double gb = eval(b).value - kIso;
    if ((gb > 0) != (ga > 0) || gb == 0) {
      bracketed = true;
      break;
    }
    a = b;
    ga = gb;
  }
  if (!bracketed) return std::nullopt;
  vec3 mid = a;
  FieldSample at = eval(a);
  if (std::abs(ga) >= s.tolerance) {
    for (int i = 0; i < s.max_bisections; ++i) {
      mid = 0.5 * (a + b);
      at = eval(mid);
      const double gm = at.value - kIso;
      if (std::abs(gm) < s.tolerance) break;
      if ((gm > 0) == (ga > 0)) {
        a = mid;
        ga = gm;
      } else {
        b = mid;
      }
    }
    if (std::abs(at.value - kIso) >= s.tolerance) return std::nullopt;
  }
  const vec3 n = glm::length(at.gradient) > 1e-12 ? -glm::normalize(at.gradient) : glm::normalize(s.fallback_direction);
  SurfacePoint out = frame_at(mid, n, s.reference_axis);
  out.evaluations = evals;
  return out;
}

}  // namespace reef
