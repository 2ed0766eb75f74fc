#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "reef/compiler/lower/lower.hpp"

namespace reef::compiler {

// State shared by the lowering of one spec.
struct LowerContext {
  Tree& tree;
  Diagnostics& diagnostics;
  std::uint64_t seed;
  std::size_t primitives;
  LowerLimits limits;
  bool limit_reported;
};

// Lowers any scene node (raw or creature), its transform and colour included.
NodeId lower_node(LowerContext& cx, const Value& v, const std::string& ptr);

}  // namespace reef::compiler
