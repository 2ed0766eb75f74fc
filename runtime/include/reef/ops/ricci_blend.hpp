#pragma once
#include <span>

#include "reef/math.hpp"

namespace reef {

// Ricci's super-elliptic blend F = (sum f_i^n)^(1/n): n = 1 is the sum, large n tends
// to the union. A negative n is a smooth intersection (n -> -inf tends to the min): F is
// 0 wherever a child is 0, and the bounds are the children's common box.
struct RicciBlend {
  double exponent = 2.0;
};

FieldSample combine(const RicciBlend& op, std::span<const FieldSample> children);
double attribute_weight(const RicciBlend& op, const FieldSample& child);

}  // namespace reef
