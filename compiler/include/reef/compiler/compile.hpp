#pragma once
// The whole path in a few calls: spec file -> checked spec -> tree -> meshes -> glTF.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "reef/compiler/lower/lower.hpp"
#include "reef/compiler/source/diagnostic.hpp"
#include "reef/compiler/source/input.hpp"
#include "reef/compiler/source/reader.hpp"
#include "reef/compiler/version.hpp"
#include "reef/compiler/timeline/timeline.hpp"
#include "reef/export/gltf.hpp"
#include "reef/mesh/mesh_tree.hpp"

namespace reef::compiler {

struct LoadedSpec {
  std::optional<CompiledSpec> spec;  // set when the spec is valid
  Diagnostics diagnostics;
  std::string hash;                  // FNV-1a of the file's bytes, hex
  std::string source;                // the file's text, for the lines under text diagnostics
  bool io_failed = false;            // the file could not be read at all
  // A spec with a timeline: the checked document (defaults filled), for its frames.
  std::optional<Timeline> timeline;
  std::shared_ptr<const Value> document;
  // Its frames as lower_frames made them while checking, for mesh_timeline, and the wall
  // time that took.
  std::shared_ptr<const std::vector<CompiledSpec>> frames;
  double frames_seconds = 0;
};

// Reads, validates and lowers one spec file; a timeline's frames `threads` at once (0: hardware).
LoadedSpec load_spec(const std::string& path, const ReaderLimits& limits = {}, unsigned threads = 0);
LoadedSpec load_spec_text(const std::string& text, const std::string& name, const ReaderLimits& limits = {},
                          unsigned threads = 0);
// The same from what read_source(path, limits.max_bytes) gave: a caller that keeps the bytes
// it read (reefc watch, comparing saves) loads exactly those.
LoadedSpec load_spec_read(const SourceRead& read, const std::string& path, const ReaderLimits& limits = {},
                          unsigned threads = 0);

struct CompileOptions {
  std::optional<QualityPreset> quality;  // overrides the spec's preset
  double time_limit_seconds = 0;          // 0: none
  unsigned threads = 0;                   // scene items meshed at once; 0: hardware
  // Mesh_3's own parallel refinement inside each item, on every core. Faster, but the mesh
  // then differs from run to run: only for a quick look, never for goldens or CI.
  bool parallel_mesher = false;
  std::function<void(const std::string& item, std::size_t evaluations, std::size_t expected)> progress;
  // Only these items (indices into the spec's, ascending, whole groups of alike items:
  // shard_items); empty: every item.
  std::vector<std::size_t> only = {};
  const std::atomic<bool>* cancel = nullptr;  // MeshOptions::cancel, for every item
};

struct ItemMesh {
  std::string name;
  MeshResult result;
  std::size_t item = 0;  // its index in the spec's items
  // An item alike others (alike_items) is meshed once in its own frame: the first of them
  // holds the mesh, the others name it here (their result.mesh empty, their status and
  // report its); each is put in place by its placement.
  std::optional<std::size_t> mesh_of = std::nullopt;  // the index in the same results
  std::optional<mat4> placement = std::nullopt;
};

// For each scene item, the first item alike it (itself when none comes before): the same
// shape below the affine map at the item's root (its transform) (tree_dump's shape_form: kinds, parameters, colours,
// patterns, materials; names and places aside) and the same expected pieces. Under
// mesh.bounds every item is its own (the bounds are checked on each surface in place).
std::vector<std::size_t> alike_items(const CompiledSpec& spec);

// Item k's mesh where the item is (model units): its own, or the one it shares, placed.
Mesh item_world_mesh(const std::vector<ItemMesh>& results, std::size_t k);

// The meshing cost of an item, estimated before any meshing: its subtree's nodes times its
// primitives (the triangles grow with the primitives, each sized by its own radius, and
// every field evaluation walks the nodes).
double item_cost(const CompiledSpec& spec, std::size_t item);

// Shard k of n (1-based) of the spec's meshes: groups of alike items handed out by cost
// (the costliest first, each to the shard with the least so far, ties to the lower shard),
// the same on every machine; the items of shard k, ascending.
std::vector<std::size_t> shard_items(const CompiledSpec& spec, std::uint32_t k, std::uint32_t n);
// How many meshes the spec's items make (groups of alike items).
std::size_t distinct_meshes(const CompiledSpec& spec);

// Whether a mesh of `found` separate pieces is what the item expects (SceneItem::pieces):
// check_pieces's error, with what set the expectation (the creature, or the spec's key).
Status check_item_pieces(const SceneItem& item, std::size_t found);

// Meshes every scene item (in parallel across items); the order follows the spec.
std::vector<ItemMesh> mesh_spec(const CompiledSpec& spec, const CompileOptions& options);

// How many of an item's features of one kind ("tentacle_tip", "arm", "bump") the mesh
// keeps: a feature counts when a mesh vertex lies within `slack` of its surface radii of
// it; a bump when the mesh reaches its apex. Bumps pushed in by half their radius or more
// may rightly vanish and are not counted.
struct Coverage {
  std::size_t present = 0;
  std::size_t total = 0;
  double fraction() const { return total ? double(present) / double(total) : 1.0; }
};
Coverage feature_coverage(const Mesh& mesh, const std::vector<Feature>& features, const std::string& item,
                          const std::string& kind, double slack = 3.0);

GltfOptions gltf_options_for(const CompiledSpec& spec, const std::string& hash, QualityPreset preset,
                             bool reproducible = true);

}  // namespace reef::compiler
