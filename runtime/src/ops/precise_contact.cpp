#include "reef/ops/precise_contact.hpp"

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
  for (std::size_t i = 0; i < children.size(); ++i) {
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
  return best;
}

double combine_values(const PreciseContact& op, std::span<const double> children) {
  double best = 0.0;
  for (std::size_t i = 0; i < children.size(); ++i) {
    double s = children[i];
    if (s > 0.0)
      for (std::size_t j = 0; j < children.size(); ++j)
        if (j != i) s += contact_term(op, children[j]).value;
    if (i == 0 || s > best) best = s;
  }
  return best;
}

}  // namespace reef
