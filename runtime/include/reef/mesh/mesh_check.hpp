#pragma once
// Mesh checks that need no CGAL: they judge the raw facets before any repair and the
// final mesh independently of the mesher.
#include <cstddef>
#include <span>
#include <string>

#include "reef/mesh/mesh.hpp"

namespace reef {

struct TopologyCheck {
  std::size_t edges_not_in_two_faces = 0;     // undirected edges with 1 or 3+ faces
  std::size_t non_manifold_vertices = 0;      // vertices whose faces do not form one fan
  std::size_t directed_edge_mismatches = 0;   // directed edges without exactly one twin
  std::size_t degenerate_faces = 0;           // faces with a repeated vertex
  std::size_t components = 0;                 // connected components (by shared edges)
  long euler_characteristic = 0;              // V - E + F
  bool manifold() const {
    return edges_not_in_two_faces == 0 && non_manifold_vertices == 0 && degenerate_faces == 0;
  }
  bool oriented() const { return directed_edge_mismatches == 0; }
  std::string describe() const;
};

// Orientation is judged only when `oriented` is true (raw facets are unoriented).
TopologyCheck check_topology(std::size_t vertex_count, std::span<const std::array<std::uint32_t, 3>> faces,
                             bool oriented);

// Signed volume of a closed mesh: positive when the faces wind outward.
double signed_volume(const Mesh& mesh);

}  // namespace reef
