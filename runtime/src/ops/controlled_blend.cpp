#include "reef/ops/controlled_blend.hpp"

#include <algorithm>

namespace reef {

namespace {

using Set = std::vector<std::uint32_t>;  // sorted child indices

Set intersect(const Set& a, const Set& b) {
  Set out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

// Bron-Kerbosch with a pivot: every maximal clique of the graph exactly once.
struct Cliques {
  const std::vector<Set>& adjacent;
  std::vector<Set>& out;
  std::size_t limit;
  bool overflow = false;

  void extend(Set& r, Set p, Set x) {
    if (overflow) return;
    if (p.empty() && x.empty()) {
      if (out.size() >= limit) overflow = true;
      else out.push_back(r);
      return;
    }
    // The pivot with most neighbours in p leaves the fewest branches.
    std::uint32_t pivot = p.empty() ? x.front() : p.front();
    std::size_t best = 0;
    for (const Set* s : {&p, &x})
      for (std::uint32_t u : *s) {
        const std::size_t n = intersect(adjacent[u], p).size();
        if (n > best) best = n, pivot = u;
      }
    Set candidates;
    std::set_difference(p.begin(), p.end(), adjacent[pivot].begin(), adjacent[pivot].end(),
                        std::back_inserter(candidates));
    for (std::uint32_t v : candidates) {
      r.insert(std::upper_bound(r.begin(), r.end(), v), v);
      extend(r, intersect(p, adjacent[v]), intersect(x, adjacent[v]));
      r.erase(std::lower_bound(r.begin(), r.end(), v));
      p.erase(std::lower_bound(p.begin(), p.end(), v));
      x.insert(std::upper_bound(x.begin(), x.end(), v), v);
    }
  }
};

}  // namespace

bool ControlledBlend::prepare(std::size_t children) {
  std::vector<Set> adjacent(children);
  for (const auto& [a, b] : edges) {
    if (a >= children || b >= children || a == b) continue;
    adjacent[a].push_back(b);
    adjacent[b].push_back(a);
  }
  for (Set& n : adjacent) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  groups.clear();
  Set all(children), r;
  for (std::size_t i = 0; i < children; ++i) all[i] = static_cast<std::uint32_t>(i);
  Cliques search{adjacent, groups, kMaxGroups};
  search.extend(r, all, {});
  // The search's order depends on pivots; a sorted list keeps ties and dumps canonical.
  std::sort(groups.begin(), groups.end());
  return !search.overflow;
}

template <FieldValue S>
Combined<S> combine(const ControlledBlend& op, std::span<const S> children) {
  Combined<S> best;  // an empty graph has no children: 0
  for (std::size_t g = 0; g < op.groups.size(); ++g) {
    S s{};
    for (std::uint32_t i : op.groups[g]) add_to(s, children[i]);
    if (g == 0 || value_of(s) > value_of(best.field)) best = {s, g};
  }
  return best;
}

template Combined<double> combine(const ControlledBlend&, std::span<const double>);
template Combined<FieldSample> combine(const ControlledBlend&, std::span<const FieldSample>);

Box combined_bounds(const ControlledBlend&, std::span<const Box> children) { return union_of(children); }
ChildSizing child_sizing(const ControlledBlend&, std::size_t) { return ChildSizing::whole; }
void write_params(const ControlledBlend& op, ParamWriter& out) {
  out.index_pairs("edges", op.edges);
  out.index_lists("groups", op.groups);
}

ControlledBlend build(std::type_identity<ControlledBlend>, ParamReader& in) {
  ControlledBlend cb;
  const std::size_t n = in.child_count();
  const auto edges = in.index_pairs("edges");
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const auto [a, b] = edges[i];
    if (a >= n || b >= n)
      in.error("edges", i, ParamError::unknown_name,
               "the edge names child " + std::to_string(std::max(a, b)) + " but there are only " + std::to_string(n) +
                   " children (numbered from 0)");
    else if (a == b)
      in.error("edges", i, ParamError::semantic, "an edge must join two different children");
    cb.edges.emplace_back(a, b);
  }
  if (!cb.prepare(n))
    in.error("edges", ParamError::limit,
             "the blend graph has more than " + std::to_string(ControlledBlend::kMaxGroups) +
                 " groups of mutually neighbouring children: expected a sparser graph");
  return cb;
}

}  // namespace reef
