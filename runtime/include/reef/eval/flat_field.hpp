#pragma once
// The tree flattened for fast evaluation: nodes in one array, parameters in arrays per
// kind, a switch instead of a visit, and a uniform grid on every wide blend so a query
// only looks at the children whose support reaches its cell.
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <vector>

#include "reef/tree.hpp"

namespace reef {

// The form the flat walk evaluates a kind in: the kind itself unless a prepared form is faster.
template <typename T>
const T& walk_form(const T& x) { return x; }
inline PreparedBend walk_form(const Bend& x) { return prepare(x); }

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
  std::size_t grid_count() const { return grids_.size(); }
  std::size_t grid_entries() const;  // children listed, over every cell of every grid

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

  // A kind's parameters in their walk form (a bend with its ends worked out).
  template <typename T>
  using WalkForm = std::decay_t<decltype(walk_form(std::declval<const T&>()))>;
  template <typename V>
  struct WalkFormArrays;
  template <typename... T>
  struct WalkFormArrays<std::variant<T...>> {
    using type = std::tuple<std::vector<WalkForm<T>>...>;
  };
  template <typename T>
  const WalkForm<T>& param(const FlatNode& n) const { return std::get<std::vector<WalkForm<T>>>(params_)[n.param]; }

  // f.template operator()<T>() for the node kind's type T.
  template <typename F>
  static decltype(auto) by_kind(NodeKind kind, F&& f) {
    switch (kind) {
#define REEF_X(name, type) \
  case NodeKind::k_##name: return f.template operator()<type>();
      REEF_NODE_KINDS(REEF_X)
#undef REEF_X
    }
    __builtin_unreachable();
  }

  std::uint32_t flatten(const Tree& tree, NodeId id);
  template <typename T>
  bool wants_grid(const FlatNode& n) const;
  void build_grid(std::uint32_t node);
  // Whether the subtree can be non-zero in the region, looking through its warps (each
  // says where its rest points lie) and combiners (each says its support from its
  // children's): a turned child's world box is loose, and a grid cell it cannot reach skips it.
  bool reaches(std::uint32_t node, const Box& region) const;
  template <typename T>
  bool reaches_as(const FlatNode& n, const Box& overlap) const;
  // The walk, for F alone (double: no vectors carried, no directions normalised) or F with
  // its gradient (FieldSample); p inside the node's bounds when culling. One function with
  // every kind's arithmetic inlined in it (flatten), calling only itself for the children:
  // left to the inliner, the streams and slot loops of the blends stay calls of their own,
  // and each blend's children then cost a call more and their running sum a trip through memory.
  template <FieldValue S>
  [[gnu::flatten, gnu::noinline]] S eval(std::uint32_t node, vec3 p) const;
  template <FieldValue S, typename T>
  S eval_as(const FlatNode& n, vec3 p) const;
  template <FieldValue S>
  S child(std::uint32_t node, vec3 p) const;  // culled here, before the call
  // The children one at a time (a grid's cell only), for a streaming combiner.
  template <FieldValue S>
  auto stream(const FlatNode& n, vec3 p) const;
  // Every child's field in a buffer, for the combiners that need them all at once; apart
  // from the walk, so its buffer does not weigh on every call's frame.
  template <FieldValue S, typename Op>
  [[gnu::noinline]] S gathered(const Op& op, const FlatNode& n, vec3 p) const;
  // Inlined even where flatten gives up (a Ricci blend's).
  template <typename F>
  [[gnu::always_inline]] inline void for_slots(const FlatNode& n, vec3 p, F&& f) const;

  FlatFieldSettings settings_;
  std::vector<FlatNode> nodes_;
  std::vector<std::uint32_t> children_;
  std::vector<Grid> grids_;
  WalkFormArrays<NodeData>::type params_;
};

}  // namespace reef
