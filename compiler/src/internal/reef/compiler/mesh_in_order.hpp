#pragma once
// Meshing whose meshes are handed out in the spec's order as soon as they are done, so
// that a writer can stream them out and a scene of any size holds only a few at once.
#include <cstddef>
#include <functional>
#include <vector>

#include "reef/compiler/compile.hpp"

namespace reef::compiler {

// Called for each slot of the results in their order, one call at a time (from whichever
// worker finished it), once it and every slot before it are done. The slot is as
// mesh_spec gives it (an alike item's status, report and placement copied from the one it
// shares); slot k may read only slots up to k's results, and the others' names, items,
// mesh_of and placements. It may move the mesh out.
using SlotDone = std::function<void(std::vector<ItemMesh>& results, std::size_t k)>;

struct InOrder {
  SlotDone done;
  // Each slot's mesh freed after its call, and a mesh begun only while fewer than this many
  // per thread are made and not yet handed out (so that a slow item early in the order, the
  // rock under a bed, holds back at most that many). 0: every mesh kept, none held back.
  std::size_t ahead_per_thread = 0;
};

// What a streaming writer lets the meshing run ahead: a few meshes per thread, enough to
// keep every thread busy past a slow item or two and nothing like a bed's hundreds.
constexpr std::size_t kMeshesAheadPerThread = 4;

// The most meshes held at once: made and not yet handed out and freed.
struct MeshingStats {
  std::size_t most_held = 0;
  std::size_t meshes = 0;  // meshes made
};

// mesh_spec, its slots handed to `in_order.done` as they come.
std::vector<ItemMesh> mesh_spec_in_order(const CompiledSpec& spec, const CompileOptions& options, const InOrder& in_order,
                                         MeshingStats* stats = nullptr);

}  // namespace reef::compiler
