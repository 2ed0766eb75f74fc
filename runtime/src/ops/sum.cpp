#include "reef/ops/sum.hpp"

namespace reef {

FieldSample combine(const Sum&, std::span<const FieldSample> children) {
  FieldSample out;
  for (const FieldSample& c : children) {
    out.value += c.value;
    out.gradient += c.gradient;
  }
  return out;
}

double attribute_weight(const Sum&, const FieldSample& child) { return child.value; }

}  // namespace reef
