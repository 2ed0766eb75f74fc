#pragma once
// The paper's bump method (section 5.2), shared by the scatter pattern and the leather
// star's bumps: start points moved onto a surface by the surface search of section 5.1,
// each kept only where it has room among the copies already kept, then pushed in by a
// seeded offset.
#include <array>
#include <map>
#include <optional>
#include <vector>

#include "reef/search/surface_search.hpp"

namespace reef::compiler {

class SurfaceScatter {
 public:
  // `cell`: the size of the hash grid's cells; any size is right, one near the usual
  // distance at which copies crowd each other is fastest.
  SurfaceScatter(FieldFunction field, SurfaceSearchSettings search, double cell);

  const FieldFunction& field() const { return field_; }
  // The surface point a start moves to by the search, or none.
  std::optional<SurfacePoint> land(vec3 start) const;
  // The largest radius up to `radius` a copy at surface point p may take so that its
  // distance to every kept copy is at least `spacing` times the sum of their radii.
  double room(vec3 p, double radius, double spacing) const;
  void keep(vec3 p, double radius);

 private:
  using Cell = std::array<long, 3>;
  Cell cell_of(vec3 p) const;

  FieldFunction field_;
  SurfaceSearchSettings search_;
  double cell_;
  std::vector<std::pair<vec3, double>> kept_;  // surface point and radius
  double largest_ = 0.0;                       // the largest kept radius
  std::map<Cell, std::vector<std::size_t>> cells_;
};

// Where a copy pushed in by `depth` along the surface's outward normal goes.
inline vec3 pushed_in(const SurfacePoint& at, double depth) { return at.point - depth * at.normal; }

}  // namespace reef::compiler
