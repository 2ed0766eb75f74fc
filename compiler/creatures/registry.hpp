#pragma once
// Every creature Reef knows, in one table: the lowering dispatches through it, the scene
// treats its items as creatures (one piece each), and the schema (so the reference) takes
// each creature's keys from it.
#include <span>
#include <string>
#include <string_view>

#include "reef/compiler/lower/context.hpp"
#include "reef/compiler/schema/kind_schema.hpp"

namespace reef::compiler {

struct CreatureEntry {
  std::string_view kind;  // the spec's `kind`
  // Reads, checks and builds one creature; every error is reported before any node is added.
  NodeId (*lower)(LowerContext& cx, const Value& spec, const std::string& ptr);
  // Its keys, their ranges and the defaults the validator fills in before `lower` reads them.
  KindSchema (*schema)();
};

std::span<const CreatureEntry> creatures();
const CreatureEntry* find_creature(std::string_view kind);

}  // namespace reef::compiler
