#pragma once
// The one door to CGAL Mesh_3: an implicit surface in, a checked triangle mesh out.
#include <array>
#include <cstdint>
#include <span>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "reef/mesh/mesh.hpp"
#include "reef/mesh/mesh_check.hpp"

namespace reef {

// How the mesher finds where a segment crosses the surface.
enum class IntersectionOracle {
  bisection,  // CGAL's own: halve the segment until it is shorter than the error bound
  illinois,   // regula falsi with the Illinois correction and a bisection guard: same bound, fewer values
};

struct MesherSettings {
  double facet_angle = 30.0;     // lower bound on triangle angles, degrees (CGAL allows up to 30)
  double facet_size = 1.0;       // upper bound on triangle circumradius, model units
  double facet_distance = 0.01;  // upper bound on facet-centre to surface distance, model units
  double relative_error = 1e-4;  // precision of the surface intersection oracle, relative to the bounding sphere
  IntersectionOracle oracle = IntersectionOracle::illinois;
  // Refine to the facet criteria first and go on in manifold mode only if the facets are not
  // yet a manifold: the same mesh, without the manifold bookkeeping through the whole
  // refinement, but a second scan of every facet when that pass is needed.
  bool defer_manifold = false;
  std::uint32_t seed = 0;        // CGAL's random generator seed: fixed for reproducible output
  // Mesh_3's TBB refinement: faster on several cores, but the mesh then differs from run
  // to run (points are inserted in whatever order the threads reach them). The function
  // and the sizing must then be safe to call from several threads at once.
  bool parallel = false;
  unsigned threads = 0;          // for the parallel mode; 0: every core
  vec3 centre{0.0};              // bounding sphere that holds the whole surface strictly inside
  double radius = 1.0;
  // Segments from a point inside the surface to one outside it. Mesh_3 starts from
  // their crossings as well as from its own random rays, so no piece is missed.
  std::vector<std::pair<vec3, vec3>> seeds;
};

// Signed function negative inside (T - F).
using ImplicitFunction = std::function<double(vec3)>;
// Local bound on triangle circumradius at a point; empty means the constant facet_size.
using SizingFunction = std::function<double(vec3)>;

struct MesherOutput {
  Mesh mesh;                 // the facets in the complex, turned out of the inside cells; positions and triangles only
  TopologyCheck raw;         // that mesh checked as it is: nothing is repaired
  bool manifold_pass = false;  // the facets met the criteria but were not a manifold: Mesh_3 went on in manifold mode
  double mesh_seconds = 0.0;   // Mesh_3 itself
  double check_seconds = 0.0;  // extracting facets and the Polygon_mesh_processing checks
};

MesherOutput mesh_implicit_surface(const ImplicitFunction& function, const SizingFunction& sizing,
                                   const MesherSettings& settings);

// Whether two faces of a closed triangle mesh cross (Polygon_mesh_processing). Apart from
// the mesher so that it can run while the mesh is shaded.
bool self_intersects(std::span<const vec3> positions, std::span<const std::array<std::uint32_t, 3>> triangles);

}  // namespace reef
