#pragma once
// Shared value types at the runtime's edges: double precision glm vectors and boxes.
#include <glm/glm.hpp>
#include <algorithm>
#include <array>
#include <limits>

namespace reef {

using vec3 = glm::dvec3;
using mat3 = glm::dmat3;
using mat4 = glm::dmat4;

// Field value and gradient at one point.
struct FieldSample {
  double value = 0.0;
  vec3 gradient{0.0};
};

// Axis-aligned box; an empty box has lo > hi.
struct Box {
  vec3 lo{std::numeric_limits<double>::infinity()};
  vec3 hi{-std::numeric_limits<double>::infinity()};

  static Box around(vec3 p, double r) { return {p - vec3(r), p + vec3(r)}; }
  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  bool contains(vec3 p) const {
    // One branch, not six: in the field walk most tests fail in no predictable order.
    return (p.x >= lo.x) & (p.x <= hi.x) & (p.y >= lo.y) & (p.y <= hi.y) & (p.z >= lo.z) & (p.z <= hi.z);
  }
  void expand(vec3 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void expand(const Box& b) {
    if (b.empty()) return;
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  Box grown(double r) const { return empty() ? *this : Box{lo - vec3(r), hi + vec3(r)}; }
  Box intersected(const Box& b) const { return {glm::max(lo, b.lo), glm::min(hi, b.hi)}; }
  vec3 centre() const { return 0.5 * (lo + hi); }
  vec3 size() const { return hi - lo; }
  double diagonal() const { return empty() ? 0.0 : glm::length(hi - lo); }
  std::array<vec3, 8> corners() const {
    return {vec3{lo.x, lo.y, lo.z}, vec3{hi.x, lo.y, lo.z}, vec3{lo.x, hi.y, lo.z}, vec3{hi.x, hi.y, lo.z},
            vec3{lo.x, lo.y, hi.z}, vec3{hi.x, lo.y, hi.z}, vec3{lo.x, hi.y, hi.z}, vec3{hi.x, hi.y, hi.z}};
  }
};

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kIso = 0.5;  // the surface is F = T with T = 0.5

}  // namespace reef
