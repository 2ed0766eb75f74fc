#pragma once
// Small helpers the creature generators share for building tree nodes.
#include <cstdint>
#include <string>
#include <vector>

#include "reef/tree.hpp"

namespace reef::compiler {

// Adds a node with its children and computes its bounds.
NodeId add_node(Tree& tree, NodeData data, std::vector<NodeId> children, std::string origin);
// Adds a primitive with an optional pattern or colour.
NodeId add_primitive(Tree& tree, NodeData data, std::string origin, std::optional<Pattern> pattern = {},
                     std::optional<Colour> colour = {});

// The matrix whose columns carry local x, y, z to the given axes, then move to origin.
mat4 frame_matrix(vec3 origin, vec3 x_axis, vec3 y_axis, vec3 z_axis);
// Rodrigues' rotation of v about a unit axis.
vec3 rotate_about(vec3 v, vec3 axis, double angle);

Mottle mottle(Colour base, Colour blotch, double frequency, double threshold, std::uint64_t seed);

}  // namespace reef::compiler
