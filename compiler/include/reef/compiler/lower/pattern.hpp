#pragma once
// Pattern nodes (ring, grid, scatter): expanded at lowering into ordinary nodes, one per
// copy of their `child` template, so dumps and goldens show every copy.
#include <string>
#include <string_view>

#include "reef/compiler/lower/context.hpp"

namespace reef::compiler {

bool is_pattern(std::string_view kind);
NodeId lower_pattern(LowerContext& cx, const Value& v, const std::string& ptr, const std::string& kind);

}  // namespace reef::compiler
