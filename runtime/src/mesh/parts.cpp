#include "reef/mesh/parts.hpp"

#include <numeric>

#include "reef/eval/evaluate.hpp"

namespace reef {

void assign_parts(const Tree& tree, NodeId node, Mesh& mesh) {
  mesh.parts.clear();
  mesh.triangle_parts.clear();
  if (!has_materials(tree, node)) return;
  // Parts are told apart by their tag's node, then merged where two tags are equal.
  std::vector<const Material*> seen;
  mesh.triangle_parts.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const vec3 centroid = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
    const Material* m = material_at(tree, node, centroid);
    std::size_t k = 0;
    while (k < seen.size() && seen[k] != m && !(seen[k] && m && *seen[k] == *m)) ++k;
    if (k == seen.size()) {
      seen.push_back(m);
      mesh.parts.push_back(m ? std::optional<Material>(*m) : std::nullopt);
    }
    mesh.triangle_parts.push_back(static_cast<std::uint32_t>(k));
  }
}

std::vector<std::vector<std::uint32_t>> triangles_by_part(const Mesh& mesh) {
  if (mesh.parts.empty() || mesh.triangle_parts.size() != mesh.triangles.size()) {
    std::vector<std::uint32_t> all(mesh.triangles.size());
    std::iota(all.begin(), all.end(), 0u);
    return {all};
  }
  std::vector<std::vector<std::uint32_t>> out(mesh.parts.size());
  for (std::uint32_t i = 0; i < mesh.triangle_parts.size(); ++i) out.at(mesh.triangle_parts[i]).push_back(i);
  return out;
}

}  // namespace reef
