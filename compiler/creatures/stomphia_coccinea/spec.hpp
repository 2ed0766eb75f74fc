#pragma once
// The anemone's spec as typed values: read once from the schema-filled spec, whose
// defaults (schema.cpp) are the only ones.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "reef/compiler/lower/context.hpp"

namespace reef::compiler::stomphia {

struct Palette {
  Colour column, column_patch, disk, disk_patch, tentacle, ring, spot, mouth;
};

struct BodySpec {
  double height, base_radius, disk_radius, column_radius, base_irregularity;
};

struct MouthSpec {
  double length, width, depth;
};

struct TentacleSpec {
  bool emergent;
  std::vector<int> cycles;  // innermost first
  double divergence;        // degrees
  double length, inner_length, base_radius, tip_radius, tip_fraction, irregularity, spacing, blend, upright;
  double clear_radius, clearance, position_irregularity, noise_scale;
  double margin_bend, inner_bend, random_bend;
  double bend_variation, centre_variation, range_variation, orientation_variation;
};

struct GlobalBendSpec {
  double angle, radius, turn;
};

struct Spec {
  double seed;
  BodySpec body;
  MouthSpec mouth;
  TentacleSpec tentacles;
  GlobalBendSpec bend;
  Palette colours;
};

// Where a spec's key was written, for its diagnostics.
struct Source {
  const Value& spec;
  std::string pointer;
  const Value& at(std::string_view group, std::string_view key) const;
  std::string pointer_of(std::string_view group, std::string_view key) const;
};

Spec read_spec(const Value& spec);

// Reports a semantic error at a key of the spec.
void report(LowerContext& cx, const Source& src, std::string_view group, std::string_view key, const std::string& message);

// The checks that need no geometry; false when the spec is not to be built.
bool check_spec(LowerContext& cx, const Spec& s, const Source& src);

}  // namespace reef::compiler::stomphia
