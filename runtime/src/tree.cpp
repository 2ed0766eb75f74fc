#include "reef/tree.hpp"

#include <array>

namespace reef {

NodeKind kind_of(const NodeData& data) {
  return std::visit([](const auto& x) { return kind_of<std::decay_t<decltype(x)>>(); }, data);
}

namespace {
template <typename F>
auto with_info(NodeKind kind, F&& f) -> decltype(f(Point::info)) {
  switch (kind) {
#define REEF_X(name, type) \
  case NodeKind::k_##name: return f(type::info);
    REEF_NODE_KINDS(REEF_X)
#undef REEF_X
  }
  return f(KindInfo{"unknown", 0, KindRole::primitive});
}
}  // namespace

std::string_view kind_name(NodeKind kind) {
  return with_info(kind, [](const KindInfo& i) { return i.name; });
}
KindRole role_of(NodeKind kind) {
  return with_info(kind, [](const KindInfo& i) { return i.role; });
}
bool is_primitive(NodeKind kind) { return role_of(kind) == KindRole::primitive; }
bool is_warp(NodeKind kind) { return role_of(kind) == KindRole::warp; }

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

Box bounds_of(const Tree& tree, const Node& node) {
  return std::visit([&](const auto& x) -> Box {
    using T = std::decay_t<decltype(x)>;
    if constexpr (PrimitiveKind<T>) {
      return bounds(x);
    } else if constexpr (CombinerKind<T>) {
      constexpr std::size_t kInline = 16;
      std::array<Box, kInline> small;
      std::vector<Box> large;
      Box* boxes = small.data();
      if (node.children.size() > kInline) {
        large.resize(node.children.size());
        boxes = large.data();
      }
      for (std::size_t i = 0; i < node.children.size(); ++i) boxes[i] = tree.node(node.children[i]).bounds;
      return combined_bounds(x, std::span<const Box>(boxes, node.children.size()));
    } else {
      return world_bounds(x, node.children.empty() ? Box{} : tree.node(node.children[0]).bounds);
    }
  }, node.data);
}

void finalise_node(Tree& tree, NodeId id) {
  for (NodeId c : tree.node(id).children) finalise_node(tree, c);
  Node& node = tree.node(id);
  node.bounds = bounds_of(tree, node);
}

}  // namespace

void Tree::finalise() {
  if (!nodes_.empty()) finalise_node(*this, root_);
}

void Tree::finalise(NodeId subtree) { finalise_node(*this, subtree); }

}  // namespace reef
