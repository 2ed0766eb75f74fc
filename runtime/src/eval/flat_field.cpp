#include "reef/eval/flat_field.hpp"

#include <array>
#include <cmath>

namespace reef {

namespace {
template <typename T>
std::uint32_t push(std::vector<T>& v, const T& x) {
  v.push_back(x);
  return static_cast<std::uint32_t>(v.size() - 1);
}
}  // namespace

FlatField::FlatField(const Tree& tree, NodeId root, const FlatFieldSettings& settings) : settings_(settings) {
  nodes_.reserve(tree.size());
  flatten(tree, root);
  if (settings_.grids)
    for (std::uint32_t i = 0; i < nodes_.size(); ++i)
      if (nodes_[i].child_count >= settings_.grid_min_children &&
          by_kind(nodes_[i].kind, [&]<typename T>() { return wants_grid<T>(nodes_[i]); }))
        build_grid(i);
}

// Only a streaming combiner reads a grid (see stream), and only one whose value ignores
// the children that are zero may leave them out.
template <typename T>
bool FlatField::wants_grid(const FlatNode& n) const {
  if constexpr (StreamingCombinerKind<T>) return ignores_zero_children(param<T>(n));
  else return false;
}

std::uint32_t FlatField::flatten(const Tree& tree, NodeId id) {
  const Node& n = tree.node(id);
  const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({kind_of(n.data), 0, 0, 0, -1, n.bounds});
  const std::uint32_t param = std::visit([&](const auto& d) {
    using D = std::decay_t<decltype(d)>;
    return push(std::get<std::vector<WalkForm<D>>>(params_), WalkForm<D>(walk_form(d)));
  }, n.data);
  // Children sit side by side so a node's slots are one range.
  const std::uint32_t first = static_cast<std::uint32_t>(children_.size());
  children_.resize(children_.size() + n.children.size());
  for (std::size_t i = 0; i < n.children.size(); ++i) {
    const std::uint32_t c = flatten(tree, n.children[i]);
    children_[first + i] = c;
  }
  nodes_[index].param = param;
  nodes_[index].first_child = first;
  nodes_[index].child_count = static_cast<std::uint32_t>(n.children.size());
  return index;
}

void FlatField::build_grid(std::uint32_t node) {
  FlatNode& fn = nodes_[node];
  Grid g;
  g.box = fn.bounds;
  if (g.box.empty()) return;
  const vec3 size = glm::max(g.box.size(), vec3(1e-12));
  // About 6 cbrt(children) roughly cubic cells along the longest axis: with each child
  // only in the cells it reaches, near the surface (where the mesher asks) they cull 18%
  // faster than 4 cbrt(children) did.
  const double target = std::cbrt(double(fn.child_count) * 216.0);
  const double cell = std::max({size.x, size.y, size.z}) / std::min<double>(target, settings_.grid_max_cells);
  for (int k = 0; k < 3; ++k) {
    g.n[k] = std::clamp(static_cast<int>(std::ceil(size[k] / cell)), 1, settings_.grid_max_cells);
    g.inverse_cell[k] = g.n[k] / size[k];
  }
  const std::size_t cells = std::size_t(g.n[0]) * g.n[1] * g.n[2];
  std::vector<std::vector<std::uint32_t>> lists(cells);
  const vec3 cell_size = size / vec3(g.n[0], g.n[1], g.n[2]);
  for (std::uint32_t slot = 0; slot < fn.child_count; ++slot) {
    const std::uint32_t child = children_[fn.first_child + slot];
    const Box& b = nodes_[child].bounds;
    if (b.empty()) continue;
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::clamp(static_cast<int>(std::floor((b.lo[k] - g.box.lo[k]) * g.inverse_cell[k])), 0, g.n[k] - 1);
      hi[k] = std::clamp(static_cast<int>(std::floor((b.hi[k] - g.box.lo[k]) * g.inverse_cell[k])), 0, g.n[k] - 1);
    }
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z) {
          // The cell a little grown, as a point's cell index is rounded.
          const vec3 c0 = g.box.lo + vec3(x, y, z) * cell_size;
          const Box region = Box{c0, c0 + cell_size}.grown(1e-9 * glm::length(size));
          if (reaches(child, region)) lists[(std::size_t(x) * g.n[1] + y) * g.n[2] + z].push_back(slot);
        }
  }
  g.start.reserve(cells + 1);
  for (const auto& l : lists) {
    g.start.push_back(static_cast<std::uint32_t>(g.items.size()));
    g.items.insert(g.items.end(), l.begin(), l.end());
  }
  g.start.push_back(static_cast<std::uint32_t>(g.items.size()));
  fn.grid = static_cast<std::int32_t>(grids_.size());
  grids_.push_back(std::move(g));
}

bool FlatField::reaches(std::uint32_t index, const Box& region) const {
  const FlatNode& n = nodes_[index];
  const Box overlap = n.bounds.intersected(region);
  if (overlap.empty()) return false;
  return by_kind(n.kind, [&]<typename T>() { return reaches_as<T>(n, overlap); });
}

template <typename T>
bool FlatField::reaches_as(const FlatNode& n, const Box& overlap) const {
  const std::uint32_t* kids = children_.data() + n.first_child;
  if constexpr (PrimitiveKind<T>) {
    return true;
  } else if constexpr (CombinerKind<T>) {
    // A child that reaches the region counts as all of it, one that does not as nothing;
    // the kind's own rule for its bounds then says whether any of its support is left.
    std::vector<Box> reached(n.child_count);
    for (std::uint32_t i = 0; i < n.child_count; ++i)
      if (reaches(kids[i], overlap)) reached[i] = overlap;
    return !combined_bounds(param<T>(n), reached).empty();
  } else {
    return reaches(kids[0], rest_region(param<T>(n), overlap));
  }
}

// The slots a blend must look at: its grid cell's list, or all of them.
template <typename F>
inline void FlatField::for_slots(const FlatNode& n, vec3 p, F&& f) const {
  if (n.grid >= 0) {
    const Grid& g = grids_[n.grid];
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(static_cast<int>((p[k] - g.box.lo[k]) * g.inverse_cell[k]), 0, g.n[k] - 1);
    const std::size_t cell = (std::size_t(c[0]) * g.n[1] + c[1]) * g.n[2] + c[2];
    for (std::uint32_t i = g.start[cell]; i < g.start[cell + 1]; ++i) f(g.items[i]);
  } else {
    for (std::uint32_t i = 0; i < n.child_count; ++i) f(i);
  }
}

template <FieldValue S>
S FlatField::child(std::uint32_t node, vec3 p) const {
  return settings_.cull && !nodes_[node].bounds.contains(p) ? S{} : eval<S>(node, p);
}

template <FieldValue S>
auto FlatField::stream(const FlatNode& n, vec3 p) const {
  return [this, &n, p](auto&& visit) {
    const std::uint32_t* kids = children_.data() + n.first_child;
    for_slots(n, p, [&](std::uint32_t i) { visit(child<S>(kids[i], p), i); });
  };
}

template <FieldValue S, typename Op>
S FlatField::gathered(const Op& op, const FlatNode& n, vec3 p) const {
  const std::uint32_t* kids = children_.data() + n.first_child;
  constexpr std::size_t kInline = 32;
  std::array<S, kInline> buf;
  std::vector<S> heap;
  S* s = buf.data();
  if (n.child_count > kInline) {
    heap.resize(n.child_count);
    s = heap.data();
  }
  for (std::uint32_t i = 0; i < n.child_count; ++i) s[i] = child<S>(kids[i], p);
  return combine<S>(op, std::span<const S>(s, n.child_count)).field;
}

// The kind's own arithmetic, as the recursive walk (evaluate.cpp) uses it.
template <FieldValue S, typename T>
S FlatField::eval_as(const FlatNode& n, vec3 p) const {
  const WalkForm<T>& x = param<T>(n);
  if constexpr (PrimitiveKind<T>) {
    if constexpr (kWithGradient<S>) return reef::sample(x, p);
    else return reef::value(x, p);
  } else if constexpr (StreamingCombinerKind<T>) {
    return combine<S>(x, stream<S>(n, p)).field;
  } else if constexpr (CombinerKind<T>) {
    return gathered<S>(x, n, p);
  } else {
    const std::uint32_t c = children_[n.first_child];
    return field_through<S>(x, p, [&](vec3 q) { return child<S>(c, q); },
                            settings_.cull ? &nodes_[c].bounds : nullptr);
  }
}

template <FieldValue S>
S FlatField::eval(std::uint32_t index, vec3 p) const {
  const FlatNode& n = nodes_[index];
  return by_kind(n.kind, [&]<typename T>() { return eval_as<S, T>(n, p); });
}

std::size_t FlatField::grid_entries() const {
  std::size_t n = 0;
  for (const Grid& g : grids_) n += g.items.size();
  return n;
}

double FlatField::value(vec3 p) const { return child<double>(0, p); }
FieldSample FlatField::sample(vec3 p) const { return child<FieldSample>(0, p); }

}  // namespace reef
