#pragma once
// What the core asks of a creature: the table of every creature Reef knows
// (compiler/creatures/registry.cpp) fills this in. The lowering dispatches through it, the
// scene treats its items as creatures (one piece each), the schema (so the reference)
// takes each creature's keys from it and the report counts the features it declares.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "reef/compiler/lower/context.hpp"
#include "reef/compiler/schema/kind_schema.hpp"

namespace reef::compiler {

// How the report tells that the mesh keeps a feature: a vertex near it (within a few of
// its radii), or the mesh rising to its apex (a bump, which may rightly sink when pushed
// in by half its radius or more).
enum class FeatureCheck : std::uint8_t { near, apex };

struct ReportedFeature {
  std::string_view kind;  // the feature's kind; the report's key is its plural + "_present"
  FeatureCheck check;
};

// A feature whose count per group the report lists (the anemone's tentacles per cycle).
struct GroupCount {
  std::string_view feature;
  std::string_view report_key;
};

struct CreatureEntry {
  std::string_view kind;  // the spec's `kind`
  // Reads, checks and builds one creature; every error is reported before any node is added.
  NodeId (*lower)(LowerContext& cx, const Value& spec, const std::string& ptr);
  // Its keys, their ranges and the defaults the validator fills in before `lower` reads them.
  KindSchema (*schema)();
  GroupCount per_group{};           // none: an empty feature
  ReportedFeature reported[4]{};    // in report order, ended by an empty kind
  std::span<const ReportedFeature> features() const;
};

std::span<const CreatureEntry> creatures();
const CreatureEntry* find_creature(std::string_view kind);
// The declaration of a reported feature kind, from whichever creature reports it.
const ReportedFeature* find_reported_feature(std::string_view kind);

}  // namespace reef::compiler
