#pragma once
// Splitting a meshed creature into its material parts, without touching the mesh itself:
// the vertices and triangles stay one closed surface, each triangle is only labelled.
#include <cstdint>
#include <vector>

#include "reef/mesh/mesh.hpp"
#include "reef/tree.hpp"

namespace reef {

// Labels every triangle with the material of the part that holds its centroid
// (material_at), filling mesh.parts in the order parts are first met. Leaves both empty
// when the subtree has no material tags.
void assign_parts(const Tree& tree, NodeId node, Mesh& mesh);

// The triangle indices of each part, in mesh.parts' order; one list of every triangle
// when the mesh has no parts.
std::vector<std::vector<std::uint32_t>> triangles_by_part(const Mesh& mesh);

}  // namespace reef
