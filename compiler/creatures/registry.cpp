#include "registry.hpp"

#include <array>

#include "dermasterias_imbricata/dermasterias.hpp"
#include "stomphia_coccinea/stomphia_coccinea.hpp"

namespace reef::compiler {

namespace {
// One line per creature.
constexpr std::array kCreatures{
    CreatureEntry{"stomphia_coccinea", &lower_stomphia, &stomphia_schema},
    CreatureEntry{"dermasterias_imbricata", &lower_dermasterias, &dermasterias_schema},
};
}  // namespace

std::span<const CreatureEntry> creatures() { return kCreatures; }

const CreatureEntry* find_creature(std::string_view kind) {
  for (const CreatureEntry& c : kCreatures)
    if (c.kind == kind) return &c;
  return nullptr;
}

}  // namespace reef::compiler
