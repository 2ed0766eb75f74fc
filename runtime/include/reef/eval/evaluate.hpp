#pragma once
#include "reef/tree.hpp"

namespace reef {

// Field value and gradient of the subtree at `id` (the root by default) at p.
FieldSample evaluate(const Tree& tree, vec3 p);
FieldSample evaluate(const Tree& tree, NodeId id, vec3 p);

// Surface colour at p: patterns and node colours blended by field weight.
Colour colour_at(const Tree& tree, vec3 p);
Colour colour_at(const Tree& tree, NodeId id, vec3 p);

}  // namespace reef
