#include "registry.hpp"

#include <array>

namespace reef::compiler {

// One line per creature: its kind, and the lowering and the schema its folder defines
// (declared here from the line, so a creature needs no include either).
#define REEF_CREATURES(X)                                              \
  X("stomphia_coccinea", lower_stomphia, stomphia_schema)              \
  X("dermasterias_imbricata", lower_dermasterias, dermasterias_schema) \
  /* every line above ends in a backslash, so a new one is one line */

#define REEF_X(kind, lower, schema) \
  NodeId lower(LowerContext& cx, const Value& spec, const std::string& ptr); \
  KindSchema schema();
REEF_CREATURES(REEF_X)
#undef REEF_X

namespace {
constexpr std::array kCreatures{
#define REEF_X(kind, lower, schema) CreatureEntry{kind, &lower, &schema},
    REEF_CREATURES(REEF_X)
#undef REEF_X
};
}  // namespace

std::span<const CreatureEntry> creatures() { return kCreatures; }

const CreatureEntry* find_creature(std::string_view kind) {
  for (const CreatureEntry& c : kCreatures)
    if (c.kind == kind) return &c;
  return nullptr;
}

}  // namespace reef::compiler
