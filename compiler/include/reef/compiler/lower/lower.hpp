#pragma once
// Spec -> BlobTree: raw nodes map one to one, creatures expand into their generators.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "reef/compiler/source/diagnostic.hpp"
#include "reef/compiler/source/document.hpp"
#include "reef/mesh/mesh_tree.hpp"
#include "reef/tree.hpp"

namespace reef::compiler {

struct SceneItem {
  std::string name;
  std::string kind;      // "stomphia_coccinea", or the raw node's kind
  NodeId root = 0;
  std::string pointer;   // where in the spec it was written
  Position position;     // and at which line and column
  // How many separate pieces its mesh must have, 0 for any: a creature is one; a raw item
  // is what its `pieces` says, any number when it says nothing.
  std::size_t pieces = 0;
  bool creature = false;
  std::string bed;  // the bed it is an instance of (the bed's name); empty for an item the scene writes
  std::string substrate;  // a bed instance's: the item it sits on
  bool pressed = false;   // a bed instance set into its substrate (root: the instance minus the substrate)
};

// A feature on the tree (reef/attr/feature.hpp) in world space, with its scene item's name:
// for tests and the fidelity report.
struct Feature : NodeFeature {
  std::string item;
};

struct CompiledSpec {
  Tree tree;
  std::vector<SceneItem> items;
  // Collected from the tree once lowered: item by item, each item's in the order of
  // reef::features_in_world (post-order). Contact does not move them.
  std::vector<Feature> features;
  // The spec's settings, whose defaults are their declarations' (lower/settings.cpp).
  std::string units;
  std::uint32_t seed{};
  QualityPreset preset{};
  MeshQuality quality;
  std::size_t max_triangles{};
  std::optional<Box> bounds;  // mesh.bounds: every surface must lie inside
  bool transmission{};
  double roughness{};
};

struct LowerLimits {
  std::size_t max_primitives = 20'000;          // of one scene item, after creatures expand
  std::size_t max_scene_primitives = 2'000'000;  // of all the items together
  std::size_t max_items = 10'000;               // scene items, after beds expand
};

// `spec` must have passed the schema (defaults filled). Semantic errors are reported
// with their pointers; nullopt when any error was found.
std::optional<CompiledSpec> lower_spec(const Value& spec, Diagnostics& diagnostics, const LowerLimits& limits = {});

}  // namespace reef::compiler
