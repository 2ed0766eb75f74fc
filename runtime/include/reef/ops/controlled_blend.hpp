#pragma once
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "reef/math.hpp"

namespace reef {

// Controlled blending after Guy and Wyvill (1995): children blend (sum) only with their
// neighbours in a blend graph; the others join as a union. Evaluated as the maximum
// over children g of (f_g + sum of f_h over g's neighbours h), the tree form
// max(blend(A, B), blend(B, C)): continuous, and non-transitive (A and C never blend).
struct ControlledBlend {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // undirected child index pairs
  // neighbours[i]: the children that blend with child i (filled by prepare()).
  std::vector<std::vector<std::uint32_t>> neighbours;
  void prepare(std::size_t children);
};

struct ControlledResult {
  FieldSample sample;
  std::size_t centre;  // the child whose neighbourhood won
};

ControlledResult combine(const ControlledBlend& op, std::span<const FieldSample> children);
// The value of combine() from the children's values alone.
double combine_values(const ControlledBlend& op, std::span<const double> children);

}  // namespace reef
