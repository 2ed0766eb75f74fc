#include "reef/mesh/mesh_check.hpp"

#include <gtest/gtest.h>

namespace reef {
namespace {

using Faces = std::vector<std::array<std::uint32_t, 3>>;

// A tetrahedron wound outward.
Faces tetrahedron(std::uint32_t o = 0) {
  return {{o + 0, o + 2, o + 1}, {o + 0, o + 1, o + 3}, {o + 1, o + 2, o + 3}, {o + 2, o + 0, o + 3}};
}

TEST(MeshCheck, AcceptsAClosedOrientedTetrahedron) {
  const TopologyCheck c = check_topology(4, tetrahedron(), true);
  EXPECT_TRUE(c.manifold()) << c.describe();
  EXPECT_TRUE(c.oriented()) << c.describe();
  EXPECT_EQ(c.components, 1u);
  EXPECT_EQ(c.euler_characteristic, 2);
}

TEST(MeshCheck, FindsAnOpenEdge) {
  Faces f = tetrahedron();
  f.pop_back();
  const TopologyCheck c = check_topology(4, f, true);
  EXPECT_EQ(c.edges_not_in_two_faces, 3u);
  EXPECT_FALSE(c.manifold());
}

TEST(MeshCheck, FindsAFlippedFace) {
  Faces f = tetrahedron();
  std::swap(f[0][1], f[0][2]);
  const TopologyCheck c = check_topology(4, f, true);
  EXPECT_TRUE(c.manifold());
  EXPECT_FALSE(c.oriented());
  // Unoriented raw facets do not judge orientation.
  EXPECT_TRUE(check_topology(4, f, false).oriented());
}

TEST(MeshCheck, FindsANonManifoldVertex) {
  // Two tetrahedra sharing one vertex (vertex 0): every edge is fine, the vertex is not.
  Faces f = tetrahedron();
  for (auto t : tetrahedron(3)) {
    for (auto& v : t) v = v == 3 ? 0 : v;
    f.push_back(t);
  }
  const TopologyCheck c = check_topology(7, f, true);
  EXPECT_EQ(c.edges_not_in_two_faces, 0u);
  EXPECT_EQ(c.non_manifold_vertices, 1u);
  EXPECT_FALSE(c.manifold());
}

TEST(MeshCheck, FindsAnEdgeWithThreeFaces) {
  Faces f = tetrahedron();
  f.push_back({0, 1, 4});
  const TopologyCheck c = check_topology(5, f, true);
  EXPECT_GT(c.edges_not_in_two_faces, 0u);
}

TEST(MeshCheck, CountsComponentsAndVolume) {
  Faces f = tetrahedron();
  for (auto t : tetrahedron(4)) f.push_back(t);
  EXPECT_EQ(check_topology(8, f, true).components, 2u);
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = tetrahedron();
  EXPECT_NEAR(signed_volume(m), 1.0 / 6.0, 1e-12);
}

}  // namespace
}  // namespace reef
