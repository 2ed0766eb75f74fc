#pragma once
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "reef/kind.hpp"
#include "reef/ops/combined.hpp"

namespace reef {

// Controlled blending after Guy and Wyvill (1995): children blend (sum) only with their
// neighbours in a blend graph. The value is the largest, over the groups of mutually
// neighbouring children (the graph's maximal cliques), of the group's sum: for a chain
// A-B-C, max(A + B, B + C), so A and C never add. A maximum of continuous sums is
// continuous; a graph with every edge is the plain sum, one with none the union.
struct ControlledBlend {
  static constexpr KindInfo info{"controlled_blend", 37, KindRole::combiner};
  static constexpr std::string_view description =
      "Controlled blending (Guy and Wyvill 1995): the value is the largest, over the groups of mutually neighbouring children in the blend graph (its maximal cliques), of the group's sum, so children that are not neighbours never add: for edges A-B and B-C, max(A + B, B + C).";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "edges", .type = ParamType::index_pairs, .description = "Pairs [i, j] of child indices (from 0) that blend with each other.", .low = ParamLimit{0}, .fallback = ParamDefault::empty_list(), .max_items = 100000},
  });
  static constexpr AttributeRule attributes = AttributeRule::winning_group;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // undirected child index pairs
  // The maximal cliques, each sorted, in a canonical order (filled by prepare()).
  std::vector<std::vector<std::uint32_t>> groups;
  // Finds the groups; false when the graph has more than kMaxGroups of them, which no
  // evaluation could afford (edges out of range or joining a child to itself are ignored).
  bool prepare(std::size_t children);
  static constexpr std::size_t kMaxGroups = 4096;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
ControlledBlend build(std::type_identity<ControlledBlend>, ParamReader& in);

// The winner is the index in groups of the group whose sum won. For double and FieldSample.
template <FieldValue S>
Combined<S> combine(const ControlledBlend& op, std::span<const S> children);

Box combined_bounds(const ControlledBlend& op, std::span<const Box> children);
// A zero child adds nothing to any group's sum.
constexpr bool ignores_zero_children(const ControlledBlend&) { return true; }
ChildSizing child_sizing(const ControlledBlend& op, std::size_t child);
void write_params(const ControlledBlend& op, ParamWriter& out);

}  // namespace reef
