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

template <FieldValue S>
Combined<S> combine(const PreciseContact& op, std::span<const S> children) {
  Combined<S> best;
  const std::size_t deformed = op.deform_first ? std::min<std::size_t>(1, children.size()) : children.size();
  for (std::size_t i = 0; i < deformed; ++i) {
    S s = children[i];
    // Only where the object exists does it deform: outside its support it stays 0.
    if (value_of(s) > 0.0)
      for (std::size_t j = 0; j < children.size(); ++j) {
        if (j == i) continue;
        const ContactTerm g = contact_term(op, value_of(children[j]));
        value_of(s) += g.value;
        add_gradient(s, g.derivative, children[j]);
      }
    if (i == 0 || value_of(s) > value_of(best.field)) best = {s, i};
  }
  // Deep inside the partner the pressed field goes below 0, which no field may.
  if (op.deform_first && value_of(best.field) < 0.0) best.field = S{};
  return best;
}

template Combined<double> combine(const PreciseContact&, std::span<const double>);
template Combined<FieldSample> combine(const PreciseContact&, std::span<const FieldSample>);

// Contact only moves surfaces by less than the band: the union of supports holds them.
// Pressed alone, child 0 stays inside its own support: the bulge is too small to reach T.
Box combined_bounds(const PreciseContact& op, std::span<const Box> children) {
  return op.deform_first ? first_of(children) : union_of(children);
}
// A partner shapes the pressed item only where it presses on it.
ChildSizing child_sizing(const PreciseContact& op, std::size_t child) {
  return op.deform_first && child > 0 ? ChildSizing::pressing : ChildSizing::whole;
}
void write_params(const PreciseContact& op, ParamWriter& out) {
  out.number("band", op.band);
  if (op.deform_first) out.flag("deform_first", true);
}

PreciseContact build(std::type_identity<PreciseContact>, ParamReader& in) { return PreciseContact{in.number("band")}; }

}  // namespace reef
