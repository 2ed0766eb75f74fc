#pragma once
// The BlobTree: primitives at the leaves, blends, CSG and warps above them.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "reef/attr/colour.hpp"
#include "reef/attr/material.hpp"
#include "reef/attr/pattern.hpp"
#include "reef/field/circle.hpp"
#include "reef/field/cone.hpp"
#include "reef/field/cylinder.hpp"
#include "reef/field/disk.hpp"
#include "reef/field/point.hpp"
#include "reef/field/segment.hpp"
#include "reef/ops/controlled_blend.hpp"
#include "reef/ops/csg.hpp"
#include "reef/ops/precise_contact.hpp"
#include "reef/ops/ricci_blend.hpp"
#include "reef/ops/sum.hpp"
#include "reef/warp/affine.hpp"
#include "reef/warp/bend.hpp"
#include "reef/warp/taper.hpp"
#include "reef/warp/twist.hpp"

namespace reef {

// Every node kind with a fixed number, so saved trees keep their meaning as kinds are
// added: never renumber, only append.
#define REEF_NODE_KINDS(X)      \
  X(point, Point, 1)            \
  X(segment, Segment, 2)        \
  X(cone, Cone, 3)              \
  X(circle, Circle, 4)          \
  X(disk, Disk, 5)              \
  X(cylinder, Cylinder, 6)      \
  X(sum, Sum, 32)               \
  X(ricci_blend, RicciBlend, 33) \
  X(union, Union, 34)           \
  X(intersection, Intersection, 35) \
  X(difference, Difference, 36) \
  X(controlled_blend, ControlledBlend, 37) \
  X(precise_contact, PreciseContact, 38) \
  X(affine, Affine, 64)         \
  X(bend, Bend, 65)             \
  X(twist, Twist, 66)           \
  X(taper, Taper, 67)

enum class NodeKind : std::uint16_t {
#define REEF_X(name, type, id) k_##name = id,
  REEF_NODE_KINDS(REEF_X)
#undef REEF_X
};

using NodeData = std::variant<
#define REEF_X(name, type, id) type,
    REEF_NODE_KINDS(REEF_X)
#undef REEF_X
    std::monostate>;

NodeKind kind_of(const NodeData& data);
std::string_view kind_name(NodeKind kind);
bool is_primitive(NodeKind kind);
bool is_warp(NodeKind kind);

using NodeId = std::uint32_t;

struct Node {
  NodeData data;
  std::vector<NodeId> children;
  std::optional<Colour> colour;    // set on a subtree root, it colours the whole subtree
  std::optional<Pattern> pattern;  // procedural colour, on primitives
  std::optional<Material> material;  // set on a subtree root, the whole subtree's material (a part)
  std::string name;                // the user's name, or empty
  std::string origin;              // where the node came from (a spec pointer), for tracing
  Box bounds;                      // world-space support: outside it F = 0 exactly
};

class Tree {
 public:
  NodeId add(Node node);
  void set_root(NodeId root) { root_ = root; }
  NodeId root() const { return root_; }
  const Node& node(NodeId id) const { return nodes_[id]; }
  Node& node(NodeId id) { return nodes_[id]; }
  std::size_t size() const { return nodes_.size(); }
  bool empty() const { return nodes_.empty(); }
  std::size_t primitive_count() const;

  // Recomputes every node's bounds bottom-up; call after building.
  void finalise();
  void finalise(NodeId subtree);
  const Box& bounds() const { return nodes_[root_].bounds; }

  // Metres per model unit, for export.
  double metres_per_unit = 0.01;

 private:
  std::vector<Node> nodes_;
  NodeId root_ = 0;
};

}  // namespace reef
