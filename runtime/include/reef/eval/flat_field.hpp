#pragma once
// The tree flattened for fast evaluation: nodes in one array, parameters in arrays per
// kind, a switch instead of a visit, and a uniform grid on every wide blend so a query
// only looks at the children whose support reaches its cell.
#include <cstdint>
#include <vector>

#include "reef/tree.hpp"

namespace reef {

struct FlatFieldSettings {
  bool cull = true;           // skip subtrees whose bounds do not hold the point
  bool grids = true;          // index the children of wide blends in a uniform grid
  std::size_t grid_min_children = 8;  // blends with fewer children need no grid
  int grid_max_cells = 24;    // per axis
};

class FlatField {
 public:
  FlatField(const Tree& tree, NodeId root, const FlatFieldSettings& settings = {});

  double value(vec3 p) const;        // F alone, what the mesher needs
  FieldSample sample(vec3 p) const;  // F and its gradient
  const Box& bounds() const { return nodes_.front().bounds; }
  std::size_t node_count() const { return nodes_.size(); }

 private:
  struct FlatNode {
    NodeKind kind;
    std::uint32_t param = 0;        // index into the kind's parameter array
    std::uint32_t first_child = 0;  // index into children_
    std::uint32_t child_count = 0;
    std::int32_t grid = -1;         // index into grids_, or -1
    Box bounds;
  };
  struct Grid {
    Box box;
    int n[3] = {1, 1, 1};
    vec3 inverse_cell{0.0};
    std::vector<std::uint32_t> start;  // per cell, into items; one extra at the end
    std::vector<std::uint32_t> items;  // child slots (0 .. child_count - 1)
  };

  std::uint32_t flatten(const Tree& tree, NodeId id);
  void build_grid(std::uint32_t node);
  // Whether the subtree can be non-zero in the region, looking through its affine maps:
  // a turned child's world box is loose, and a grid cell it cannot reach skips it.
  bool reaches(std::uint32_t node, const Box& region) const;
  FieldSample eval(std::uint32_t node, vec3 p) const;
  // The same walk without gradients: no vectors carried, no directions normalised.
  double eval_value(std::uint32_t node, vec3 p) const;  // p inside the node's bounds
  [[gnu::noinline]] double neighbourhood_value(const FlatNode& n, vec3 p) const;
  template <typename F>
  void for_slots(const FlatNode& n, vec3 p, F&& f) const;

  FlatFieldSettings settings_;
  std::vector<FlatNode> nodes_;
  std::vector<std::uint32_t> children_;
  std::vector<Grid> grids_;
  std::vector<Point> points_;
  std::vector<Segment> segments_;
  std::vector<Cone> cones_;
  std::vector<Circle> circles_;
  std::vector<Disk> disks_;
  std::vector<Cylinder> cylinders_;
  std::vector<RicciBlend> riccis_;
  std::vector<ControlledBlend> controlled_;
  std::vector<PreciseContact> contacts_;
  std::vector<Affine> affines_;
  std::vector<Bend> bends_;
  std::vector<BendEnds> bend_ends_;
  std::vector<Twist> twists_;
  std::vector<Taper> tapers_;
};

}  // namespace reef
