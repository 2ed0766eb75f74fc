#pragma once
#include "reef/tree.hpp"

namespace reef {

// Field value and gradient of the subtree at `id` (the root by default) at p.
FieldSample evaluate(const Tree& tree, vec3 p);
FieldSample evaluate(const Tree& tree, NodeId id, vec3 p);

// Surface colour at p: patterns and node colours blended by field weight.
Colour colour_at(const Tree& tree, vec3 p);
Colour colour_at(const Tree& tree, NodeId id, vec3 p);

// The material of the part that holds p (tagged nodes, found as colours are: for blends the
// child with the largest field); null where p lies in an untagged part.
const Material* material_at(const Tree& tree, NodeId id, vec3 p);
// Whether any node of the subtree carries a material tag.
bool has_materials(const Tree& tree, NodeId id);

}  // namespace reef
