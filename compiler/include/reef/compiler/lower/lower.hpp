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
};

// What a creature generator placed, for tests and the fidelity report.
struct Feature {
  std::string item;     // the scene item's name
  std::string kind;     // "tentacle_tip", "tentacle_base", ...
  int group = 0;        // the tentacle's cycle, innermost 0
  vec3 position{0.0};   // world space
  vec3 direction{0.0};  // the surface normal there, or the feature's axis
  double radius = 0.0;
  double length = 0.0;  // a tentacle's or an arm's length along its axis
  double depth = 0.0;   // how far below the surface a bump's centre was pushed
  double angle_degrees = 0.0;  // an arm's azimuth
  double area = 0.0;    // the surface area a bump grid covered (on the first bump of an arm)
};

struct CompiledSpec {
  Tree tree;
  std::vector<SceneItem> items;
  std::vector<Feature> features;
  std::string units = "cm";
  std::uint32_t seed = 1;
  QualityPreset preset = QualityPreset::preview;
  MeshQuality quality;
  std::size_t max_triangles = 5'000'000;
  std::optional<Box> bounds;  // mesh.bounds: every surface must lie inside
  bool transmission = false;
  double roughness = 0.45;
};

struct LowerLimits {
  std::size_t max_primitives = 20'000;  // after creatures expand
};

// `spec` must have passed the schema (defaults filled). Semantic errors are reported
// with their pointers; nullopt when any error was found.
std::optional<CompiledSpec> lower_spec(const Value& spec, Diagnostics& diagnostics, const LowerLimits& limits = {});

}  // namespace reef::compiler
