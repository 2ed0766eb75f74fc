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
    for (std::uint32_t i = 0; i < nodes_.size(); ++i) {
      const NodeKind k = nodes_[i].kind;
      // A grid leaves out the children that are zero in a cell: not for a smooth intersection.
      const bool intersects = k == NodeKind::k_ricci_blend && riccis_[nodes_[i].param].exponent < 0;
      if ((k == NodeKind::k_sum || k == NodeKind::k_ricci_blend || k == NodeKind::k_union) && !intersects &&
          nodes_[i].child_count >= settings_.grid_min_children)
        build_grid(i);
    }
}

std::uint32_t FlatField::flatten(const Tree& tree, NodeId id) {
  const Node& n = tree.node(id);
  const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({kind_of(n.data), 0, 0, 0, -1, n.bounds});
  std::uint32_t param = 0;
  std::visit([&](const auto& d) {
    using D = std::decay_t<decltype(d)>;
    if constexpr (std::is_same_v<D, Point>) param = push(points_, d);
    else if constexpr (std::is_same_v<D, Segment>) param = push(segments_, d);
    else if constexpr (std::is_same_v<D, Cone>) param = push(cones_, d);
    else if constexpr (std::is_same_v<D, Circle>) param = push(circles_, d);
    else if constexpr (std::is_same_v<D, Disk>) param = push(disks_, d);
    else if constexpr (std::is_same_v<D, Cylinder>) param = push(cylinders_, d);
    else if constexpr (std::is_same_v<D, RicciBlend>) param = push(riccis_, d);
    else if constexpr (std::is_same_v<D, ControlledBlend>) param = push(controlled_, d);
    else if constexpr (std::is_same_v<D, PreciseContact>) param = push(contacts_, d);
    else if constexpr (std::is_same_v<D, Affine>) param = push(affines_, d);
    else if constexpr (std::is_same_v<D, Bend>) {
      param = push(bends_, d);
      bend_ends_.push_back(bend_ends(d));
    }
    else if constexpr (std::is_same_v<D, Twist>) param = push(twists_, d);
    else if constexpr (std::is_same_v<D, Taper>) param = push(tapers_, d);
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
  const std::uint32_t* kids = children_.data() + n.first_child;
  switch (n.kind) {
    case NodeKind::k_affine: {
      // The region seen from the child's frame: the box of its turned corners (an affine
      // map keeps convex hulls), a hair larger for rounding.
      const Affine& a = affines_[n.param];
      Box local;
      for (const vec3& c : overlap.corners()) local.expand(vec3(a.inverse * glm::dvec4(c, 1.0)));
      return reaches(kids[0], local.grown(1e-9 * (1.0 + local.diagonal())));
    }
    case NodeKind::k_bend: {
      // The bend keeps x, as its walk does.
      const Box& rest = nodes_[kids[0]].bounds;
      return overlap.hi.x >= rest.lo.x && overlap.lo.x <= rest.hi.x;
    }
    case NodeKind::k_sum:
    case NodeKind::k_union:
    case NodeKind::k_ricci_blend:
      // Zero where every child is zero.
      for (std::uint32_t i = 0; i < n.child_count; ++i)
        if (reaches(kids[i], overlap)) return true;
      return false;
    default: return true;
  }
}

// The slots a blend must look at: its grid cell's list, or all of them.
template <typename F>
void FlatField::for_slots(const FlatNode& n, vec3 p, F&& f) const {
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

FieldSample FlatField::eval(std::uint32_t index, vec3 p) const {
  const FlatNode& n = nodes_[index];
  if (settings_.cull && !n.bounds.contains(p)) return {};
  const std::uint32_t* kids = children_.data() + n.first_child;
  auto warped = [&](vec3 q, const mat3& j) {
    FieldSample s = eval(kids[0], q);
    s.gradient = glm::transpose(j) * s.gradient;
    return s;
  };
  switch (n.kind) {
    case NodeKind::k_point: return reef::sample(points_[n.param], p);
    case NodeKind::k_segment: return reef::sample(segments_[n.param], p);
    case NodeKind::k_cone: return reef::sample(cones_[n.param], p);
    case NodeKind::k_circle: return reef::sample(circles_[n.param], p);
    case NodeKind::k_disk: return reef::sample(disks_[n.param], p);
    case NodeKind::k_cylinder: return reef::sample(cylinders_[n.param], p);
    case NodeKind::k_sum: {
      FieldSample out;
      for_slots(n, p, [&](std::uint32_t i) {
        const FieldSample s = eval(kids[i], p);
        out.value += s.value;
        out.gradient += s.gradient;
      });
      return out;
    }
    case NodeKind::k_union: {
      FieldSample out;
      for_slots(n, p, [&](std::uint32_t i) {
        const FieldSample s = eval(kids[i], p);
        if (s.value > out.value) out = s;
      });
      return out;
    }
    case NodeKind::k_ricci_blend: {
      const double e = riccis_[n.param].exponent;
      double total = 0.0;
      vec3 grad(0.0);
      bool empty = false;
      for_slots(n, p, [&](std::uint32_t i) {
        const FieldSample s = eval(kids[i], p);
        if (s.value <= 0.0) {
          empty = empty || e < 0.0;
          return;
        }
        const double pw = std::pow(s.value, e - 1.0);
        total += pw * s.value;
        grad += pw * s.gradient;
      });
      if (empty || total <= 0.0) return {};
      const double f = std::pow(total, 1.0 / e);
      return {f, (f / total) * grad};
    }
    case NodeKind::k_intersection:
    case NodeKind::k_difference:
    case NodeKind::k_controlled_blend:
    case NodeKind::k_precise_contact: {
      constexpr std::size_t kInline = 16;
      std::array<FieldSample, kInline> buf;
      std::vector<FieldSample> heap;
      FieldSample* s = buf.data();
      if (n.child_count > kInline) {
        heap.resize(n.child_count);
        s = heap.data();
      }
      for (std::uint32_t i = 0; i < n.child_count; ++i) s[i] = eval(kids[i], p);
      const std::span<const FieldSample> span(s, n.child_count);
      if (n.kind == NodeKind::k_intersection) return combine(Intersection{}, span).sample;
      if (n.kind == NodeKind::k_difference) return combine(Difference{}, span).sample;
      if (n.kind == NodeKind::k_controlled_blend) return combine(controlled_[n.param], span).sample;
      return combine(contacts_[n.param], span).sample;
    }
    case NodeKind::k_affine: {
      const Affine& a = affines_[n.param];
      return warped(vec3(a.inverse * glm::dvec4(p, 1.0)), mat3(a.inverse));
    }
    case NodeKind::k_bend: {
      const Bend& b = bends_[n.param];
      std::array<vec3, 4> rest;
      const int count = bend_preimages(b, bend_ends_[n.param], p, rest);
      FieldSample best = eval(kids[0], rest[0]);
      int which = 0;
      for (int i = 1; i < count; ++i) {
        const FieldSample s = eval(kids[0], rest[i]);
        if (s.value > best.value) {
          best = s;
          which = i;
        }
      }
      best.gradient = glm::transpose(inverse_jacobian(b, rest[which])) * best.gradient;
      return best;
    }
    case NodeKind::k_twist: {
      const WarpedPoint w = warp(twists_[n.param], p);
      return warped(w.point, w.jacobian);
    }
    case NodeKind::k_taper: {
      const WarpedPoint w = warp(tapers_[n.param], p);
      return warped(w.point, w.jacobian);
    }
  }
  return {};
}

double FlatField::eval_value(std::uint32_t index, vec3 p) const {
  const FlatNode& n = nodes_[index];
  const std::uint32_t* kids = children_.data() + n.first_child;
  // Culled before the call: most children of a blend are far from any one point.
  auto child = [&](std::uint32_t slot, vec3 q) {
    const std::uint32_t c = kids[slot];
    return settings_.cull && !nodes_[c].bounds.contains(q) ? 0.0 : eval_value(c, q);
  };
  switch (n.kind) {
    case NodeKind::k_point: return reef::value(points_[n.param], p);
    case NodeKind::k_segment: return reef::value(segments_[n.param], p);
    case NodeKind::k_cone: return reef::value(cones_[n.param], p);
    case NodeKind::k_circle: return reef::value(circles_[n.param], p);
    case NodeKind::k_disk: return reef::value(disks_[n.param], p);
    case NodeKind::k_cylinder: return reef::value(cylinders_[n.param], p);
    case NodeKind::k_sum: {
      double out = 0.0;
      for_slots(n, p, [&](std::uint32_t i) { out += child(i, p); });
      return out;
    }
    case NodeKind::k_union: {
      double out = 0.0;
      for_slots(n, p, [&](std::uint32_t i) { out = std::max(out, child(i, p)); });
      return out;
    }
    case NodeKind::k_ricci_blend: {
      const double e = riccis_[n.param].exponent;
      double total = 0.0;
      bool empty = false;
      for_slots(n, p, [&](std::uint32_t i) {
        const double v = child(i, p);
        if (v > 0.0) total += std::pow(v, e - 1.0) * v;
        else empty = empty || e < 0.0;
      });
      return empty || total <= 0.0 ? 0.0 : std::pow(total, 1.0 / e);
    }
    case NodeKind::k_intersection: {
      if (n.child_count == 0) return 0.0;
      double out = child(0, p);
      for (std::uint32_t i = 1; i < n.child_count; ++i) out = std::min(out, child(i, p));
      return out;
    }
    case NodeKind::k_difference: {
      if (n.child_count == 0) return 0.0;
      double out = child(0, p);
      for (std::uint32_t i = 1; i < n.child_count; ++i) out = std::min(out, 2.0 * kIso - std::min(child(i, p), 2.0 * kIso));
      return out;
    }
    case NodeKind::k_controlled_blend:
    case NodeKind::k_precise_contact: return neighbourhood_value(n, p);
    case NodeKind::k_affine: return child(0, vec3(affines_[n.param].inverse * glm::dvec4(p, 1.0)));
    case NodeKind::k_bend: {
      // Only the preimages inside the child's bounds, so no test is left for the child.
      std::array<vec3, 4> rest;
      const int count = bend_preimages(bends_[n.param], bend_ends_[n.param], p, rest,
                                       settings_.cull ? &nodes_[kids[0]].bounds : nullptr);
      double best = 0.0;  // every field is >= 0
      for (int i = 0; i < count; ++i) best = std::max(best, eval_value(kids[0], rest[i]));
      return best;
    }
    case NodeKind::k_twist: return child(0, warp(twists_[n.param], p).point);
    case NodeKind::k_taper: return child(0, warp(tapers_[n.param], p).point);
  }
  return 0.0;
}

// Apart from the walk, so its buffer does not weigh on every call's frame.
double FlatField::neighbourhood_value(const FlatNode& n, vec3 p) const {
  const std::uint32_t* kids = children_.data() + n.first_child;
  constexpr std::size_t kInline = 32;
  std::array<double, kInline> buf;
  std::vector<double> heap;
  double* v = buf.data();
  if (n.child_count > kInline) {
    heap.resize(n.child_count);
    v = heap.data();
  }
  for (std::uint32_t i = 0; i < n.child_count; ++i) {
    const std::uint32_t c = kids[i];
    v[i] = settings_.cull && !nodes_[c].bounds.contains(p) ? 0.0 : eval_value(c, p);
  }
  const std::span<const double> span(v, n.child_count);
  return n.kind == NodeKind::k_controlled_blend ? combine_values(controlled_[n.param], span)
                                                : combine_values(contacts_[n.param], span);
}

double FlatField::value(vec3 p) const {
  return settings_.cull && !nodes_.front().bounds.contains(p) ? 0.0 : eval_value(0, p);
}
FieldSample FlatField::sample(vec3 p) const { return eval(0, p); }

}  // namespace reef
