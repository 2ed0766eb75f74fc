#include <gtest/gtest.h>

#include "reef/eval/evaluate.hpp"
#include "reef/mesh/mesh_tree.hpp"
#include "support/helpers.hpp"

namespace reef {
namespace {

Tree single(NodeData data) {
  Tree t;
  Node n;
  n.data = std::move(data);
  t.set_root(t.add(std::move(n)));
  t.finalise();
  return t;
}

TEST(Mesher, SphereIsAClosedManifoldOnItsTrueSurface) {
  const Tree t = single(Point{{0, 0, 0}, {Kernel::wyvill, 1.0}});
  MeshOptions o;
  o.quality = quality_for(QualityPreset::preview);
  const MeshResult r = mesh_tree(t, t.root(), o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(test::is_closed_manifold(r.mesh));
  EXPECT_EQ(r.report.final_check.euler_characteristic, 2);
  for (const vec3& p : r.mesh.positions) ASSERT_NEAR(glm::length(p), 1.0, 1e-3);
  // Facet centres stay within the requested facet distance of the sphere.
  double worst = 0;
  for (const auto& tri : r.mesh.triangles) {
    const vec3 c = (r.mesh.positions[tri[0]] + r.mesh.positions[tri[1]] + r.mesh.positions[tri[2]]) / 3.0;
    worst = std::max(worst, 1.0 - glm::length(c));
  }
  EXPECT_LT(worst, 2 * r.report.settings.facet_distance);
  // Normals come from the gradient: radial for a sphere.
  for (std::size_t i = 0; i < r.mesh.positions.size(); ++i)
    ASSERT_NEAR(glm::dot(r.mesh.normals[i], glm::normalize(r.mesh.positions[i])), 1.0, 1e-3);
}

TEST(Mesher, TorusHasGenusOne) {
  const Tree t = single(Circle{{0, 0, 0}, {0, 1, 0}, 1.0, {Kernel::wyvill, 0.3}});
  MeshOptions o;
  const MeshResult r = mesh_tree(t, t.root(), o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(test::is_closed_manifold(r.mesh));
  EXPECT_EQ(r.report.final_check.euler_characteristic, 0);
  for (const vec3& p : r.mesh.positions) {
    const double ring = std::hypot(p.x, p.z);
    ASSERT_NEAR(std::hypot(ring - 1.0, p.y), 0.3, 1e-3);
  }
}

TEST(Mesher, SameSeedSameMesh) {
  const Tree t = single(Segment{{0, 0, 0}, {1, 1, 0}, {Kernel::wyvill, 0.4}});
  MeshOptions o;
  const MeshResult a = mesh_tree(t, t.root(), o), b = mesh_tree(t, t.root(), o);
  ASSERT_TRUE(a.status.ok());
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
}

TEST(Mesher, NothingToMeshIsAnError) {
  Tree t;
  Node a, b, top;
  a.data = Point{{0, 0, 0}, {Kernel::wyvill, 0.5}};
  b.data = Point{{5, 0, 0}, {Kernel::wyvill, 0.5}};
  top.data = Intersection{};
  top.children = {t.add(a), t.add(b)};
  t.set_root(t.add(top));
  t.finalise();
  const MeshResult r = mesh_tree(t, t.root(), MeshOptions{});
  EXPECT_EQ(r.status.code, StatusCode::nothing_to_mesh);
}

TEST(Mesher, SeparatePiecesAreAnErrorForOneCreature) {
  Tree t;
  Node a, b, top;
  a.data = Point{{0, 0, 0}, {Kernel::wyvill, 0.5}};
  b.data = Point{{3, 0, 0}, {Kernel::wyvill, 0.5}};
  top.data = Sum{};
  top.children = {t.add(a), t.add(b)};
  t.set_root(t.add(top));
  t.finalise();
  MeshOptions o;
  o.quality.facet_size = 0.02;
  const MeshResult r = mesh_tree(t, t.root(), o);
  EXPECT_EQ(r.status.code, StatusCode::mesh_components) << r.status.message;
  o.max_components = 2;
  const MeshResult two = mesh_tree(t, t.root(), o);
  ASSERT_TRUE(two.status.ok()) << two.status.message;
  EXPECT_TRUE(test::is_closed_manifold(two.mesh, 2));
}

TEST(Mesher, TriangleBudgetIsEnforced) {
  const Tree t = single(Point{{0, 0, 0}, {Kernel::wyvill, 1.0}});
  MeshOptions o;
  o.max_triangles = 10;
  EXPECT_EQ(mesh_tree(t, t.root(), o).status.code, StatusCode::triangle_budget);
}

}  // namespace
}  // namespace reef

namespace reef {
namespace {

// The fidelity report's first-order distances against surfaces whose true distance is known.
TEST(Fidelity, MatchesTheExactDistanceForASphereAndATorus) {
  for (int shape = 0; shape < 2; ++shape) {
    Tree t;
    Node n;
    if (shape == 0) n.data = Point{{0, 0, 0}, {Kernel::wyvill, 1.0}};
    else n.data = Circle{{0, 0, 0}, {0, 1, 0}, 1.0, {Kernel::wyvill, 0.35}};
    t.set_root(t.add(n));
    t.finalise();
    MeshOptions o;
    o.quality = quality_for(QualityPreset::draft);
    const MeshResult r = mesh_tree(t, t.root(), o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    auto exact = [&](vec3 p) {
      if (shape == 0) return std::abs(glm::length(p) - 1.0);
      return std::abs(std::hypot(std::hypot(p.x, p.z) - 1.0, p.y) - 0.35);
    };
    double max_v = 0, max_c = 0, mean_c = 0;
    for (const vec3& p : r.mesh.positions) max_v = std::max(max_v, exact(p));
    for (const auto& tri : r.mesh.triangles) {
      const double e = exact((r.mesh.positions[tri[0]] + r.mesh.positions[tri[1]] + r.mesh.positions[tri[2]]) / 3.0);
      max_c = std::max(max_c, e);
      mean_c += e;
    }
    mean_c /= double(r.mesh.triangles.size());
    const Fidelity& f = r.report.fidelity;
    EXPECT_NEAR(f.max_centroid_error, max_c, 0.05 * max_c) << shape;
    EXPECT_NEAR(f.mean_centroid_error, mean_c, 0.05 * mean_c) << shape;
    EXPECT_LT(f.max_vertex_error, 1e-3);
    EXPECT_LT(max_v, 1e-3);
    EXPECT_GT(max_c, 1e-4);  // a draft mesh visibly cuts the curve
    EXPECT_EQ(f.components, 1u);
    EXPECT_EQ(f.genus, shape == 0 ? 0 : 1);
  }
}

}  // namespace
}  // namespace reef
