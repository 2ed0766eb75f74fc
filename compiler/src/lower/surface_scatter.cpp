#include "surface_scatter.hpp"

#include <algorithm>
#include <cmath>

namespace reef::compiler {

SurfaceScatter::SurfaceScatter(FieldFunction field, SurfaceSearchSettings search, double cell)
    : field_(std::move(field)), search_(search), cell_(cell) {}

std::optional<SurfacePoint> SurfaceScatter::land(vec3 start) const { return find_surface(field_, start, search_); }

SurfaceScatter::Cell SurfaceScatter::cell_of(vec3 p) const {
  return {std::lround(std::floor(p.x / cell_)), std::lround(std::floor(p.y / cell_)), std::lround(std::floor(p.z / cell_))};
}

double SurfaceScatter::room(vec3 p, double radius, double spacing) const {
  // A kept copy at spacing x (radius + largest) or farther cannot lower the radius, and
  // one nearer lies within `reach` cells: the result is the minimum over every kept copy.
  const long reach = std::lround(std::ceil(spacing * (radius + largest_) / cell_));
  const Cell c = cell_of(p);
  for (long dx = -reach; dx <= reach; ++dx)
    for (long dy = -reach; dy <= reach; ++dy)
      for (long dz = -reach; dz <= reach; ++dz) {
        const auto it = cells_.find({c[0] + dx, c[1] + dy, c[2] + dz});
        if (it == cells_.end()) continue;
        for (std::size_t j : it->second) radius = std::min(radius, glm::length(p - kept_[j].first) / spacing - kept_[j].second);
      }
  return radius;
}

void SurfaceScatter::keep(vec3 p, double radius) {
  cells_[cell_of(p)].push_back(kept_.size());
  kept_.emplace_back(p, radius);
  largest_ = std::max(largest_, radius);
}

}  // namespace reef::compiler
