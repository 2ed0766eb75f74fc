#include "reef/ops/csg.hpp"

namespace reef {

Selected combine(const Union&, std::span<const FieldSample> children) {
  Selected best{children.empty() ? FieldSample{} : children[0], 0};
  for (std::size_t i = 1; i < children.size(); ++i)
    if (children[i].value > best.sample.value) best = {children[i], i};
  return best;
}

Selected combine(const Intersection&, std::span<const FieldSample> children) {
  Selected best{children.empty() ? FieldSample{} : children[0], 0};
  for (std::size_t i = 1; i < children.size(); ++i)
    if (children[i].value < best.sample.value) best = {children[i], i};
  return best;
}

Selected combine(const Difference&, std::span<const FieldSample> children) {
  if (children.empty()) return {{}, 0};
  Selected best{children[0], 0};
  for (std::size_t i = 1; i < children.size(); ++i) {
    const FieldSample& b = children[i];
    const bool clamped = b.value >= 2.0 * kIso;
    const FieldSample cut{2.0 * kIso - std::min(b.value, 2.0 * kIso), clamped ? vec3(0.0) : -b.gradient};
    if (cut.value < best.sample.value) best = {cut, i};
  }
  return best;
}

}  // namespace reef
