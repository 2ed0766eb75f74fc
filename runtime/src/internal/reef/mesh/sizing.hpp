#pragma once
// A sizing field from the skeleton radii: triangles no larger than a multiple of the
// local surface radius, so thin tentacle tips and bumps keep their length at every
// preset while broad surfaces get large triangles.
#include <vector>

#include "reef/tree.hpp"

namespace reef {

struct SizingSettings {
  double radius_factor = 1.5;  // largest triangle circumradius as a multiple of the local surface radius
  double min_size = 0.0;       // never finer than this (model units)
  double max_size = 1.0;       // never coarser than this: the preset's facet size
  int resolution = 48;         // cells along the longest axis of the lookup grid
  // Around what a difference cuts away, sizes shrink to this fraction of the usual and
  // grow back with distance: the crease where the two surfaces meet is sharp, and a
  // triangle across it strays in proportion to its size, not its square.
  double crease_factor = 0.1;
  double crease_grading = 0.5;  // size gained per unit of distance from the cut
  // Parts thicker than the thinnest may take relatively larger triangles, up to this
  // factor, growing as the square root of their radius over the thinnest one's: thin
  // tips keep radius_factor, broad surfaces need fewer triangles across.
  double thick_factor = 1.0;
};

class SizingField {
 public:
  SizingField(const Tree& tree, NodeId root, const SizingSettings& settings);
  double operator()(vec3 p) const;
  double smallest_radius() const { return smallest_; }
  std::size_t features() const { return features_; }
  // Triangles the features thinner than `below` need (tentacles, bumps), which a coarse
  // grid of the surface misses: their side area over the local triangle size squared.
  double thin_triangles(double below) const;

 private:
  SizingSettings settings_;
  Box box_;
  int n_[3] = {1, 1, 1};
  vec3 inverse_cell_{0.0};
  std::vector<double> cells_;  // the smallest surface radius reaching each cell
  struct Crease {
    Box box;      // the cut piece, world space
    double size;  // the triangle size at its boundary
  };
  std::vector<Crease> creases_;
  std::vector<std::pair<double, double>> thin_;  // (radius, length) of every piece
  double smallest_ = 0.0;
  std::size_t features_ = 0;
};

}  // namespace reef
