#pragma once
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
  double surface_error = 0.002;  // largest facet distance to the surface, fraction of the bounds diagonal
  double facet_size = 0.05;      // largest triangle circumradius, fraction of the bounds diagonal
  double facet_angle = 30.0;     // smallest triangle angle, degrees
  double radius_factor = 1.5;    // triangles at most this many local surface radii across (the sizing field)
  bool sizing = true;            // follow the skeleton radii; off: one global facet size
};

enum class QualityPreset : std::uint8_t { draft, preview, final };
MeshQuality quality_for(QualityPreset preset);
std::optional<QualityPreset> preset_from_name(std::string_view name);
std::string_view preset_name(QualityPreset preset);

struct MeshOptions {
  MeshQuality quality;
  std::uint32_t seed = 0x5eef;           // CGAL's random seed; fixed so output is reproducible
  std::size_t max_triangles = 5'000'000;  // a larger mesh is an error, not an out-of-memory
  std::size_t max_components = 1;         // a creature is one piece
  double time_limit_seconds = 0.0;        // 0: no limit
  // Called now and then while meshing, with the field evaluations so far and an estimate
  // of how many the whole mesh takes (from the surface the seeding grid found).
  std::function<void(std::size_t evaluations, std::size_t expected)> progress;
};

// How far the mesh lies from the true surface, by the first-order distance |F - T| / |grad F|.
struct Fidelity {
  double max_vertex_error = 0, mean_vertex_error = 0;      // model units
  double max_centroid_error = 0, mean_centroid_error = 0;  // model units, at face centroids
  double diagonal = 0;                                      // of the mesh's bounding box
  std::size_t components = 0;
  long genus = 0;  // total over components
  double max_relative() const { return diagonal > 0 ? std::max(max_vertex_error, max_centroid_error) / diagonal : 0; }
};
Fidelity measure_fidelity(const Mesh& mesh, const std::function<FieldSample(vec3)>& field);

struct MeshReport {
  MesherSettings settings;     // what CGAL was given
  TopologyCheck raw;           // Mesh_3's facets before any repair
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

// Meshes the subtree at `node` and checks the result; a mesh that fails a check comes
// back with a non-ok status, never as a silent bad mesh.
MeshResult mesh_tree(const Tree& tree, NodeId node, const MeshOptions& options);

}  // namespace reef
