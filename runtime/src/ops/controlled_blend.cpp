#include "reef/ops/controlled_blend.hpp"

#include <algorithm>

namespace reef {

void ControlledBlend::prepare(std::size_t children) {
  neighbours.assign(children, {});
  for (const auto& [a, b] : edges) {
    if (a >= children || b >= children || a == b) continue;
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  }
  for (auto& n : neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
}

ControlledResult combine(const ControlledBlend& op, std::span<const FieldSample> children) {
  ControlledResult best{{}, 0};
  bool first = true;
  for (std::size_t g = 0; g < children.size(); ++g) {
    if (children[g].value <= 0.0 && !first) continue;  // a zero centre cannot beat a neighbourhood that holds it
    FieldSample s = children[g];
    if (g < op.neighbours.size())
      for (std::uint32_t h : op.neighbours[g]) {
        s.value += children[h].value;
        s.gradient += children[h].gradient;
      }
    if (first || s.value > best.sample.value) best = {s, g};
    first = false;
  }
  return best;
}

double combine_values(const ControlledBlend& op, std::span<const double> children) {
  double best = 0.0;
  bool first = true;
  for (std::size_t g = 0; g < children.size(); ++g) {
    if (children[g] <= 0.0 && !first) continue;
    double s = children[g];
    if (g < op.neighbours.size())
      for (std::uint32_t h : op.neighbours[g]) s += children[h];
    if (first || s > best) best = s;
    first = false;
  }
  return best;
}

}  // namespace reef
