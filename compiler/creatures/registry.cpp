#include <array>

#include "reef/compiler/lower/creatures.hpp"

namespace reef::compiler {

using enum FeatureCheck;

// One line per creature: its kind, the lowering and the schema its folder defines
// (declared here from the line, so a creature needs no include either), the feature the
// report counts per group, and the features whose presence on the mesh it reports.
#define REEF_CREATURES(X)                                                                                      \
  X("stomphia_coccinea", lower_stomphia, stomphia_schema, {"tentacle_base", "tentacles_per_cycle"},          \
    {{"tentacle_tip", near}})                                                                                  \
  X("dermasterias_imbricata", lower_dermasterias, dermasterias_schema, {}, {{"arm", near}, {"bump", apex}}) \
  /* every entry above ends in a backslash, so a new one is one entry */

#define REEF_X(kind, lower, schema, ...) \
  NodeId lower(LowerContext& cx, const Value& spec, const std::string& ptr); \
  KindSchema schema();
REEF_CREATURES(REEF_X)
#undef REEF_X

namespace {
constexpr std::array kCreatures{
#define REEF_X(kind, lower, schema, ...) CreatureEntry{kind, &lower, &schema, __VA_ARGS__},
    REEF_CREATURES(REEF_X)
#undef REEF_X
};
}  // namespace

std::span<const ReportedFeature> CreatureEntry::features() const {
  std::size_t n = 0;
  while (n < std::size(reported) && !reported[n].kind.empty()) ++n;
  return {reported, n};
}

std::span<const CreatureEntry> creatures() { return kCreatures; }

const CreatureEntry* find_creature(std::string_view kind) {
  for (const CreatureEntry& c : kCreatures)
    if (c.kind == kind) return &c;
  return nullptr;
}

const ReportedFeature* find_reported_feature(std::string_view kind) {
  for (const CreatureEntry& c : kCreatures)
    for (const ReportedFeature& f : c.features())
      if (f.kind == kind) return &f;
  return nullptr;
}

}  // namespace reef::compiler
