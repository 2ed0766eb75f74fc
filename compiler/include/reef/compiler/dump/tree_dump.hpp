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

}  // namespace reef::compiler
