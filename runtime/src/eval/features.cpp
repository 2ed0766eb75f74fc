#include "reef/eval/features.hpp"

namespace reef {

namespace {

struct FeatureWalk {
  const Tree& tree;
  std::vector<bool> seen;
  std::vector<NodeId> warps;  // the warps above the node visited, outermost first
  std::vector<NodeFeature> out;

  NodeFeature carried(NodeFeature f) const {
    for (auto w = warps.rbegin(); w != warps.rend(); ++w)
      std::visit([&f](const auto& x) {
        if constexpr (WarpKind<std::decay_t<decltype(x)>>) {
          f.direction = direction_to_world(x, f.position, f.direction);
          f.position = to_world(x, f.position);
        }
      }, tree.node(*w).data);
    return f;
  }

  void visit(NodeId id) {
    if (seen[id]) return;
    seen[id] = true;
    const Node& node = tree.node(id);
    const bool warp = is_warp(kind_of(node.data));
    if (warp) warps.push_back(id);
    for (NodeId child : node.children) visit(child);
    if (warp) warps.pop_back();
    for (const NodeFeature& f : node.features) out.push_back(carried(f));
  }
};

}  // namespace

std::vector<NodeFeature> features_in_world(const Tree& tree, NodeId root) {
  FeatureWalk walk{tree, std::vector<bool>(tree.size(), false), {}, {}};
  walk.visit(root);
  return std::move(walk.out);
}

}  // namespace reef
