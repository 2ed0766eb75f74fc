#include "reef/tree.hpp"

namespace reef {

NodeKind kind_of(const NodeData& data) {
  struct Visitor {
#define REEF_X(name, type, id) \
  NodeKind operator()(const type&) const { return NodeKind::k_##name; }
    REEF_NODE_KINDS(REEF_X)
#undef REEF_X
    NodeKind operator()(const std::monostate&) const { return NodeKind::k_sum; }
  };
  return std::visit(Visitor{}, data);
}

std::string_view kind_name(NodeKind kind) {
  switch (kind) {
#define REEF_X(name, type, id) \
  case NodeKind::k_##name: return #name;
    REEF_NODE_KINDS(REEF_X)
#undef REEF_X
  }
  return "unknown";
}

bool is_primitive(NodeKind kind) { return static_cast<int>(kind) < 32; }
bool is_warp(NodeKind kind) { return static_cast<int>(kind) >= 64; }

NodeId Tree::add(Node node) {
  nodes_.push_back(std::move(node));
  return static_cast<NodeId>(nodes_.size() - 1);
}

std::size_t Tree::primitive_count() const {
  std::size_t n = 0;
  for (const Node& node : nodes_) n += is_primitive(kind_of(node.data)) ? 1 : 0;
  return n;
}

namespace {
struct BoundsOf {
  const Tree& tree;
  const Node& node;
  Box children_union() const {
    Box b;
    for (NodeId c : node.children) b.expand(tree.node(c).bounds);
    return b;
  }
  Box first_child() const { return node.children.empty() ? Box{} : tree.node(node.children[0]).bounds; }
  Box operator()(const Point& p) const { return bounds(p); }
  Box operator()(const Segment& p) const { return bounds(p); }
  Box operator()(const Cone& p) const { return bounds(p); }
  Box operator()(const Circle& p) const { return bounds(p); }
  Box operator()(const Disk& p) const { return bounds(p); }
  Box operator()(const Cylinder& p) const { return bounds(p); }
  Box operator()(const Sum&) const { return children_union(); }
  Box operator()(const RicciBlend& r) const { return r.exponent < 0 ? children_common() : children_union(); }
  Box operator()(const Union&) const { return children_union(); }
  Box children_common() const {
    if (node.children.empty()) return {};
    Box b = tree.node(node.children[0]).bounds;
    for (NodeId c : node.children) b = b.intersected(tree.node(c).bounds);
    return b;
  }
  Box operator()(const Intersection&) const { return children_common(); }
  Box operator()(const Difference&) const { return first_child(); }
  Box operator()(const ControlledBlend&) const { return children_union(); }
  // Contact only moves surfaces by less than the band: the union of supports holds them.
  // Pressed alone, child 0 stays inside its own support: the bulge is too small to reach T.
  Box operator()(const PreciseContact& x) const { return x.deform_first ? first_child() : children_union(); }
  Box operator()(const Affine& w) const { return deform_bounds(w, first_child()); }
  Box operator()(const Bend& w) const { return deform_bounds(w, first_child()); }
  Box operator()(const Twist& w) const { return deform_bounds(w, first_child()); }
  Box operator()(const Taper& w) const { return deform_bounds(w, first_child()); }
  Box operator()(const std::monostate&) const { return {}; }
};

void finalise_node(Tree& tree, NodeId id) {
  for (NodeId c : tree.node(id).children) finalise_node(tree, c);
  Node& node = tree.node(id);
  node.bounds = std::visit(BoundsOf{tree, node}, node.data);
}
}  // namespace

void Tree::finalise() {
  if (!nodes_.empty()) finalise_node(*this, root_);
}

void Tree::finalise(NodeId subtree) { finalise_node(*this, subtree); }

}  // namespace reef
