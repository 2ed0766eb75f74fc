#pragma once
#include <atomic>
#include <cstddef>
#include <functional>
#include <string_view>
#include <optional>

#include "reef/mesh/mesher.hpp"
#include "reef/status.hpp"
#include "reef/tree.hpp"

namespace reef {

// How finely to mesh, as bounds relative to the model's size rather than raw CGAL numbers.
struct MeshQuality {
  double surface_error = 0.002;  // CGAL's facet distance bound, fraction of the bounds diagonal (faces stray up to twice it)
  double facet_size = 0.05;      // largest triangle circumradius, fraction of the bounds diagonal
  double facet_angle = 30.0;     // smallest triangle angle, degrees
  double radius_factor = 1.5;    // triangles at most this many local surface radii across (the sizing field)
  double crease_factor = 1.0;    // sizes around what a difference cuts away, as a fraction (1: no change)
  double thick_factor = 1.0;     // thicker parts take relatively larger triangles, up to this factor (sizing)
  bool sizing = true;            // follow the skeleton radii; off: one global facet size
  // Refine to the facet criteria first and enter Mesh_3's manifold mode only if the facets
  // are then not a manifold (MesherSettings::defer_manifold). It pays where the criteria
  // alone give a manifold (the fine preset); at coarse sizes thin tips leave a few bad edges,
  // and the second scan costs more than the bookkeeping it saves.
  bool defer_manifold = false;
};

enum class QualityPreset : std::uint8_t { draft, preview, final };
MeshQuality quality_for(QualityPreset preset);
std::optional<QualityPreset> preset_from_name(std::string_view name);
std::string_view preset_name(QualityPreset preset);

struct MeshOptions {
  MeshQuality quality;
  std::uint32_t seed = 0x5eef;           // CGAL's random seed; fixed so output is reproducible
  std::size_t max_triangles = 5'000'000;  // a larger mesh is an error, not an out-of-memory
  std::size_t pieces = 1;                 // exactly this many separate pieces (0: any); a creature is one
  double time_limit_seconds = 0.0;        // 0: no limit
  std::optional<Box> must_fit;            // the surface must lie inside this box, or it is an error
  IntersectionOracle oracle = IntersectionOracle::illinois;  // bisection only to measure against
  bool cache_values = true;               // answer the mesher's repeated points from a cache
  bool value_only = true;                 // false: the mesher's values come from the full sample (to measure against)
  bool concurrent_checks = true;          // test self-intersection on a second thread while shading
  // Mesh_3's own parallel refinement on `mesher_threads` (0: every core). Faster, but NOT
  // reproducible: the triangles differ from run to run. Off unless asked for by name.
  bool parallel_mesher = false;
  unsigned mesher_threads = 0;
  // Called now and then while meshing, with the field evaluations so far and an estimate
  // of how many the whole mesh takes (from the surface the seeding grid found).
  std::function<void(std::size_t evaluations, std::size_t expected)> progress;
  // When set and true, meshing stops at its next check (every 2^16 values) with
  // StatusCode::cancelled: reefc watch drops a compile that a newer save supersedes.
  const std::atomic<bool>* cancel = nullptr;
};

// An upper bound on the distance from p to the surface F = T: the distance to a surface
// point found along the gradient (or, where that finds none near its first-order guess,
// the nearest along the 26 directions to a cube's faces, edges and corners), capped at
// `cap`. The first-order |F - T| / |grad F| is no bound at all at the creases of CSG.
// `value` is F alone, for the steps that need no gradient.
double surface_distance_bound(const std::function<FieldSample(vec3)>& field, const std::function<double(vec3)>& value,
                              vec3 p, double cap);

// How far the mesh lies from the true surface: upper bounds on the distance from its
// vertices and face centroids to the surface (surface_distance_bound).
struct Fidelity {
  double max_vertex_error = 0, mean_vertex_error = 0;      // model units
  double max_centroid_error = 0, mean_centroid_error = 0;  // model units, at face centroids
  double diagonal = 0;                                      // of the mesh's bounding box
  std::size_t components = 0;
  long genus = 0;  // total over components
  double max_relative() const { return diagonal > 0 ? std::max(max_vertex_error, max_centroid_error) / diagonal : 0; }
};
// `topology` is the mesh's own check (for components and genus); `concurrent` lets half
// the work run on a second thread, with the same result.
Fidelity measure_fidelity(const Mesh& mesh, const TopologyCheck& topology, const std::function<FieldSample(vec3)>& field,
                          const std::function<double(vec3)>& value, bool concurrent = false);

struct MeshReport {
  MesherSettings settings;     // what CGAL was given
  TopologyCheck raw;           // Mesh_3's facets before any repair
  bool manifold_pass = false;  // Mesh_3 needed its manifold mode after the facet criteria
  TopologyCheck final_check;   // the written mesh, checked independently of CGAL
  std::size_t field_evaluations = 0;
  std::size_t expected_evaluations = 0;  // the progress estimate made before meshing
  double seconds = 0.0;          // the whole of mesh_tree
  double mesher_seconds = 0.0;   // inside Mesh_3
  double check_seconds = 0.0;    // facet extraction and CGAL's checks
  Fidelity fidelity;
};

struct MeshResult {
  Status status;
  Mesh mesh;
  MeshReport report;
};

// Whether a mesh of `found` separate pieces is what was expected (`expected` 0: any
// number): an error naming both counts and what the difference means when not.
Status check_pieces(std::size_t found, std::size_t expected);

// Meshes the subtree at `node` and checks the result; a mesh that fails a check comes
// back with a non-ok status, never as a silent bad mesh.
MeshResult mesh_tree(const Tree& tree, NodeId node, const MeshOptions& options);

}  // namespace reef
