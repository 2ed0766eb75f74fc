#pragma once
// Every creature Reef knows, in one table: the lowering dispatches through it and the
// scene treats its items as creatures (one piece each).
#include <span>
#include <string>
#include <string_view>

#include "reef/compiler/lower/context.hpp"

namespace reef::compiler {

struct CreatureEntry {
  std::string_view kind;  // the spec's `kind`
  // Reads, checks and builds one creature; every error is reported before any node is added.
  NodeId (*lower)(LowerContext& cx, const Value& spec, const std::string& ptr);
};

std::span<const CreatureEntry> creatures();
const CreatureEntry* find_creature(std::string_view kind);

}  // namespace reef::compiler
