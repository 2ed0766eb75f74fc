#include "reef/mesh/sizing.hpp"

#include <cmath>
#include <limits>

namespace reef {

namespace {

struct Piece {
  Box box;        // world space
  double radius;  // local surface radius there, in world units
  bool cut;       // taken away by a difference: its rim is a crease
};

using Chain = std::vector<const NodeData*>;  // warps from the root down

Box world_box(Box b, const Chain& chain) {
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    std::visit([&](const auto& w) {
      if constexpr (WarpKind<std::decay_t<decltype(w)>>) b = world_bounds(w, b);
    }, **it);
  }
  return b;
}

// How much the warps above shrink lengths at most.
double shrink(const Chain& chain) {
  double s = 1.0;
  for (const NodeData* d : chain)
    std::visit([&](const auto& w) {
      if constexpr (WarpKind<std::decay_t<decltype(w)>>) s *= length_scale(w);
    }, *d);
  return s;
}

void collect(const Tree& tree, NodeId id, Chain& chain, bool cut, std::vector<Piece>& out) {
  const Node& n = tree.node(id);
  std::visit([&](const auto& x) {
    using T = std::decay_t<decltype(x)>;
    if constexpr (PrimitiveKind<T>) {
      const double scale = shrink(chain);
      std::vector<SizingPiece> pieces;
      sizing_hint(x, pieces);
      for (const SizingPiece& p : pieces) out.push_back({world_box(p.box, chain), p.radius * scale, cut});
    } else if constexpr (CombinerKind<T>) {
      for (std::size_t i = 0; i < n.children.size(); ++i) {
        const ChildSizing role = child_sizing(x, i);
        if (role == ChildSizing::pressing) {
          std::vector<Piece> partner;
          collect(tree, n.children[i], chain, cut, partner);
          const Box own = world_box(tree.node(n.children[0]).bounds, chain);
          for (const Piece& p : partner)
            if (!p.box.intersected(own).empty()) out.push_back(p);
          continue;
        }
        collect(tree, n.children[i], chain, cut || role == ChildSizing::cut, out);
      }
    } else {
      chain.push_back(&n.data);
      for (NodeId c : n.children) collect(tree, c, chain, cut, out);
      chain.pop_back();
    }
  }, n.data);
}

}  // namespace

SizingField::SizingField(const Tree& tree, NodeId root, const SizingSettings& settings) : settings_(settings) {
  std::vector<Piece> pieces;
  Chain chain;
  collect(tree, root, chain, false, pieces);
  for (const Piece& p : pieces)
    if (p.cut) creases_.push_back({p.box, settings_.crease_factor * settings_.radius_factor * p.radius});
  features_ = pieces.size();
  for (const Piece& p : pieces) {
    const vec3 ext = p.box.size();
    thin_.emplace_back(p.radius, std::max({ext.x, ext.y, ext.z}));
  }
  box_ = tree.node(root).bounds;
  smallest_ = std::numeric_limits<double>::infinity();
  for (const Piece& p : pieces) smallest_ = std::min(smallest_, p.radius);
  if (box_.empty()) return;
  const vec3 size = glm::max(box_.size(), vec3(1e-12));
  const double cell = std::max({size.x, size.y, size.z}) / settings_.resolution;
  for (int k = 0; k < 3; ++k) {
    n_[k] = std::clamp(static_cast<int>(std::ceil(size[k] / cell)), 1, settings_.resolution);
    inverse_cell_[k] = n_[k] / size[k];
  }
  cells_.assign(std::size_t(n_[0]) * n_[1] * n_[2], std::numeric_limits<double>::infinity());
  for (const Piece& p : pieces) {
    // Only where the surface is: the piece's box grown by its radius covers its surface.
    const Box b = p.box.grown(p.radius);
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::clamp(static_cast<int>(std::floor((b.lo[k] - box_.lo[k]) * inverse_cell_[k])), 0, n_[k] - 1);
      hi[k] = std::clamp(static_cast<int>(std::floor((b.hi[k] - box_.lo[k]) * inverse_cell_[k])), 0, n_[k] - 1);
    }
    // Stored as the size it allows, over radius_factor.
    const double allowed = p.radius * std::min(settings_.thick_factor, std::sqrt(p.radius / smallest_));
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z) {
          double& c = cells_[(std::size_t(x) * n_[1] + y) * n_[2] + z];
          c = std::min(c, allowed);
        }
  }
}

double SizingField::thin_triangles(double below) const {
  double t = 0;
  for (const auto& [r, len] : thin_) {
    if (r >= below) continue;
    const double size = std::clamp(settings_.radius_factor * r, settings_.min_size, settings_.max_size);
    t += 2.0 * kPi * r * len / (size * size);
  }
  return t;
}

double SizingField::operator()(vec3 p) const {
  double r = std::numeric_limits<double>::infinity();
  if (!cells_.empty()) {
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(static_cast<int>((p[k] - box_.lo[k]) * inverse_cell_[k]), 0, n_[k] - 1);
    r = cells_[(std::size_t(c[0]) * n_[1] + c[1]) * n_[2] + c[2]];
  }
  double size = settings_.radius_factor * r;
  for (const Crease& c : creases_) {
    const vec3 outside = glm::max(glm::max(c.box.lo - p, p - c.box.hi), vec3(0.0));
    size = std::min(size, c.size + settings_.crease_grading * glm::length(outside));
  }
  return std::clamp(size, settings_.min_size, settings_.max_size);
}

}  // namespace reef
