#pragma once
#include <vector>

#include "reef/tree.hpp"

namespace reef {

// The features on the subtree at `root`, in root's space: each carried up through every
// warp above its node, up to and including `root`, innermost first (positions by the warp's
// to_world, directions by its direction_to_world). In post-order,
// a node's features after its children's, children in order; a node that two parents
// share gives its features once, through the first path.
std::vector<NodeFeature> features_in_world(const Tree& tree, NodeId root);

}  // namespace reef
