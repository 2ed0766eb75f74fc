#include "reef/ops/ricci_blend.hpp"

#include <cmath>

namespace reef {

FieldSample combine(const RicciBlend& op, std::span<const FieldSample> children) {
  const double n = op.exponent;
  double total = 0.0;
  vec3 grad_total(0.0);
  for (const FieldSample& c : children) {
    if (c.value <= 0.0) {
      if (n < 0.0) return {};  // a smooth intersection is empty outside any child
      continue;
    }
    const double pow_nm1 = std::pow(c.value, n - 1.0);
    total += pow_nm1 * c.value;
    grad_total += pow_nm1 * c.gradient;
  }
  if (total <= 0.0) return {};
  const double f = std::pow(total, 1.0 / n);
  // grad F = F^(1-n) sum f_i^(n-1) grad f_i
  return {f, (f / total) * grad_total};
}

double attribute_weight(const RicciBlend& op, const FieldSample& child) {
  return child.value > 0.0 ? std::pow(child.value, op.exponent) : 0.0;
}

}  // namespace reef
