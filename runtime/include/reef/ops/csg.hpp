#pragma once
#include <cstddef>
#include <span>

#include "reef/math.hpp"

namespace reef {

// CSG on fields: union = max, intersection = min, difference A \ B = min(f_A, 2T - f_B).
struct Union {};
struct Intersection {};
struct Difference {};

// The result and the index of the child that produced it (its attributes are used).
struct Selected {
  FieldSample sample;
  std::size_t child;
};

Selected combine(const Union&, std::span<const FieldSample> children);
Selected combine(const Intersection&, std::span<const FieldSample> children);
// children[0] minus the union of the others; the subtrahend is clamped to [0, 2T] so
// that a sum above 1 cannot push the result below 0.
Selected combine(const Difference&, std::span<const FieldSample> children);

}  // namespace reef
