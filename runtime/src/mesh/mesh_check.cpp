#include "reef/mesh/mesh_check.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace reef {

namespace {
std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; }

struct DisjointSets {
  std::vector<std::uint32_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};
}  // namespace

std::string TopologyCheck::describe() const {
  std::ostringstream os;
  os << edges_not_in_two_faces << " edges not in exactly two faces, " << non_manifold_vertices
     << " non-manifold vertices, " << directed_edge_mismatches << " mis-oriented edges, " << degenerate_faces
     << " degenerate faces, " << components << " components";
  return os.str();
}

TopologyCheck check_topology(std::size_t vertex_count, std::span<const std::array<std::uint32_t, 3>> faces,
                             bool oriented) {
  TopologyCheck out;
  std::unordered_map<std::uint64_t, std::uint32_t> undirected, directed;
  undirected.reserve(faces.size() * 3);
  directed.reserve(faces.size() * 3);
  for (const auto& f : faces) {
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) ++out.degenerate_faces;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = f[i], b = f[(i + 1) % 3];
      ++undirected[edge_key(std::min(a, b), std::max(a, b))];
      ++directed[edge_key(a, b)];
    }
  }
  for (const auto& [key, count] : undirected) out.edges_not_in_two_faces += count != 2 ? 1 : 0;
  if (oriented) {
    for (const auto& [key, count] : directed) {
      const auto a = static_cast<std::uint32_t>(key >> 32), b = static_cast<std::uint32_t>(key & 0xffffffffu);
      const auto twin = directed.find(edge_key(b, a));
      if (count != 1 || twin == directed.end() || twin->second != 1) ++out.directed_edge_mismatches;
    }
  }
  // A manifold vertex's faces form one fan: joining faces that share an edge through the
  // vertex must leave exactly one group per vertex.
  std::vector<std::vector<std::uint32_t>> faces_of(vertex_count);
  for (std::uint32_t i = 0; i < faces.size(); ++i)
    for (std::uint32_t v : faces[i]) if (v < vertex_count) faces_of[v].push_back(i);
  for (std::uint32_t v = 0; v < vertex_count; ++v) {
    const auto& fs = faces_of[v];
    if (fs.empty()) continue;
    DisjointSets sets(fs.size());
    for (std::size_t i = 0; i < fs.size(); ++i)
      for (std::size_t j = i + 1; j < fs.size(); ++j) {
        int shared = 0;
        for (std::uint32_t a : faces[fs[i]])
          for (std::uint32_t b : faces[fs[j]]) shared += (a == b) ? 1 : 0;
        if (shared >= 2) sets.join(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
      }
    std::size_t groups = 0;
    for (std::size_t i = 0; i < fs.size(); ++i) groups += sets.find(static_cast<std::uint32_t>(i)) == i ? 1 : 0;
    if (groups != 1) ++out.non_manifold_vertices;
  }
  DisjointSets comps(vertex_count);
  std::vector<bool> used(vertex_count, false);
  for (const auto& f : faces) {
    for (std::uint32_t v : f) if (v < vertex_count) used[v] = true;
    if (f[0] < vertex_count && f[1] < vertex_count && f[2] < vertex_count) {
      comps.join(f[0], f[1]);
      comps.join(f[1], f[2]);
    }
  }
  std::size_t used_count = 0;
  for (std::uint32_t v = 0; v < vertex_count; ++v) {
    if (!used[v]) continue;
    ++used_count;
    out.components += comps.find(v) == v ? 1 : 0;
  }
  out.euler_characteristic = static_cast<long>(used_count) - static_cast<long>(undirected.size()) + static_cast<long>(faces.size());
  return out;
}

double signed_volume(const Mesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles)
    v += glm::dot(mesh.positions[t[0]], glm::cross(mesh.positions[t[1]], mesh.positions[t[2]]));
  return v / 6.0;
}

}  // namespace reef
