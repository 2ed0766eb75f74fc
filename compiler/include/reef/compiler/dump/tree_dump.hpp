#pragma once
#include <string>

#include "reef/compiler/lower/lower.hpp"

namespace reef::compiler {

// The compiled tree as canonical JSON: sorted keys, shortest round-trip numbers, and
// node ids taken from the spec pointer that made each node, so that unrelated edits
// leave them alone. Byte-identical for the same spec on every run and platform.
std::string dump_tree(const CompiledSpec& spec);

// One scene item's subtree in the same canonical form: equal dumps mesh alike.
std::string dump_item(const CompiledSpec& spec, std::size_t item);

// A subtree's canonical form without what only names it (ids, origins, names, bounds):
// the kinds, parameters, colours, patterns and materials the mesher sees, so that equal
// forms mesh to the same triangles wherever the subtree sits in the spec.
std::string shape_form(const Tree& tree, NodeId node);

}  // namespace reef::compiler
