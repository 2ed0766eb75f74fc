#include "reef/ops/precise_contact.hpp"

#include <algorithm>

namespace reef {

ContactTerm contact_term(const PreciseContact& op, double a) {
  if (a >= kIso) return {kIso - a, -1.0};
  const double w = op.band;
  const double x = (kIso - a) / w;
  if (x >= 1.0) return {0.0, 0.0};
  // h(x) = w x (1 - x)^2; dh/da = dh/dx * dx/da = -(1 - x)(1 - 3x)
  return {w * x * (1 - x) * (1 - x), -(1 - x) * (1 - 3 * x)};
}

ContactResult combine(const PreciseContact& op, std::span<const FieldSample> children) {
  ContactResult best{{}, 0};
  const std::size_t deformed = op.deform_first ? std::min<std::size_t>(1, children.size()) : children.size();
  for (std::size_t i = 0; i < deformed; ++i) {
    FieldSample s = children[i];
    // Only where the object exists does it deform: outside its support it stays 0.
    if (s.value > 0.0)
      for (std::size_t j = 0; j < children.size(); ++j) {
        if (j == i) continue;
        const ContactTerm g = contact_term(op, children[j].value);
        s.value += g.value;
        s.gradient += g.derivative * children[j].gradient;
      }
    if (i == 0 || s.value > best.sample.value) best = {s, i};
  }
  // Deep inside the partner the pressed field goes below 0, which no field may.
  if (op.deform_first && best.sample.value < 0.0) best.sample = {};
  return best;
}

double combine_values(const PreciseContact& op, std::span<const double> children) {
  double best = 0.0;
  const std::size_t deformed = op.deform_first ? std::min<std::size_t>(1, children.size()) : children.size();
  for (std::size_t i = 0; i < deformed; ++i) {
    double s = children[i];
    if (s > 0.0)
      for (std::size_t j = 0; j < children.size(); ++j)
        if (j != i) s += contact_term(op, children[j]).value;
    if (i == 0 || s > best) best = s;
  }
  return op.deform_first ? std::max(best, 0.0) : best;
}

}  // namespace reef
