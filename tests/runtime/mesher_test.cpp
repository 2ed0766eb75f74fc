#include <gtest/gtest.h>

#include "reef/attr/random.hpp"
#include "reef/eval/evaluate.hpp"
#include "reef/mesh/sizing.hpp"
#include "reef/mesh/mesh_tree.hpp"
#include "support/helpers.hpp"

namespace reef {
namespace {

using test::single;

NodeId leaf(Tree& t, NodeData data) {
  Node n;
  n.data = std::move(data);
  return t.add(std::move(n));
}

// Makes an operator over `children` the tree's root and finalises the tree.
void root_over(Tree& t, NodeData op, std::vector<NodeId> children) {
  Node n;
  n.data = std::move(op);
  n.children = std::move(children);
  t.set_root(t.add(std::move(n)));
  t.finalise();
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

// The Illinois search stops at the same bound as CGAL's bisection, with fewer field values.
TEST(Mesher, IllinoisOracleFindsTheSurfaceWithFewerValues) {
  const Tree t = single(Circle{{0, 0, 0}, {0, 1, 0}, 1.0, {Kernel::wyvill, 0.3}});
  std::size_t evaluations[2] = {0, 0};
  for (int fast = 0; fast < 2; ++fast) {
    MeshOptions o;
    o.oracle = fast ? IntersectionOracle::illinois : IntersectionOracle::bisection;
    o.cache_values = fast == 1;
    const MeshResult r = mesh_tree(t, t.root(), o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_TRUE(test::is_closed_manifold(r.mesh));
    EXPECT_EQ(r.report.final_check.euler_characteristic, 0);
    // Half the bracket CGAL stops at: its relative bound times the half-diagonal of the
    // bounding sphere's box.
    const double tolerance = r.report.settings.relative_error * r.report.settings.radius * std::sqrt(3.0);
    for (const vec3& p : r.mesh.positions) ASSERT_NEAR(std::hypot(std::hypot(p.x, p.z) - 1.0, p.y), 0.3, tolerance);
    evaluations[fast] = r.report.field_evaluations;
  }
  EXPECT_LT(double(evaluations[1]), 0.6 * double(evaluations[0]));
}

// Mesh_3's parallel mode, on two threads: a different mesh each run, but still closed,
// manifold, of the right genus and on the surface; the count covers every thread's values.
TEST(Mesher, ParallelModeIsStillAClosedManifoldOnTheSurface) {
  const Tree t = single(Circle{{0, 0, 0}, {0, 1, 0}, 1.0, {Kernel::wyvill, 0.3}});
  MeshOptions o;
  o.parallel_mesher = true;
  o.mesher_threads = 2;
  const MeshResult r = mesh_tree(t, t.root(), o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(r.report.settings.parallel);
  EXPECT_TRUE(test::is_closed_manifold(r.mesh));
  EXPECT_EQ(r.report.final_check.euler_characteristic, 0);
  const double tolerance = r.report.settings.relative_error * r.report.settings.radius * std::sqrt(3.0);
  for (const vec3& p : r.mesh.positions) ASSERT_NEAR(std::hypot(std::hypot(p.x, p.z) - 1.0, p.y), 0.3, tolerance);
  EXPECT_GT(r.report.field_evaluations, 10 * r.mesh.triangles.size());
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
  root_over(t, Intersection{},
            {leaf(t, Point{{0, 0, 0}, {Kernel::wyvill, 0.5}}), leaf(t, Point{{5, 0, 0}, {Kernel::wyvill, 0.5}})});
  const MeshResult r = mesh_tree(t, t.root(), MeshOptions{});
  EXPECT_EQ(r.status.code, StatusCode::nothing_to_mesh);
}

TEST(Mesher, SeparatePiecesAreAnErrorForOneCreature) {
  Tree t;
  root_over(t, Sum{}, {leaf(t, Point{{0, 0, 0}, {Kernel::wyvill, 0.5}}), leaf(t, Point{{3, 0, 0}, {Kernel::wyvill, 0.5}})});
  MeshOptions o;
  o.quality.facet_size = 0.02;
  const MeshResult r = mesh_tree(t, t.root(), o);
  EXPECT_EQ(r.status.code, StatusCode::mesh_components) << r.status.message;
  o.pieces = 2;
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

// Around what a difference cuts away the triangles shrink, and grow back with distance.
TEST(Sizing, CreasesOfADifferenceGetFinerTriangles) {
  Tree t;
  const NodeId body = leaf(t, Point{{0, 0, 0}, {Kernel::wyvill, 1.0}});
  const NodeId cut = leaf(t, Segment{{-0.3, 1.0, 0}, {0.3, 1.0, 0}, {Kernel::wyvill, 0.1}});
  root_over(t, Difference{}, {body, cut});
  SizingSettings s;
  s.radius_factor = 1.5;
  s.crease_factor = 0.1;
  s.crease_grading = 0.5;
  const SizingField plain_field(t, t.root(), SizingSettings{1.5, 0.0, 1.0, 48, 1.0, 0.5});
  const SizingField creased(t, t.root(), s);
  // At the cut: a tenth of the usual 1.5 x 0.1; far from it, the body's own size.
  EXPECT_NEAR(creased({0, 1.0, 0}), 0.1 * 1.5 * 0.1, 1e-12);
  EXPECT_GT(plain_field({0, 1.0, 0}), 0.14);
  EXPECT_DOUBLE_EQ(creased({0, -1.0, 0}), plain_field({0, -1.0, 0}));
  // 0.6 above the cut's box (its skeleton grown by its radius, top at y = 1.1): the
  // crease size plus half of that distance.
  EXPECT_NEAR(creased({0, 1.7, 0}), 0.015 + 0.5 * 0.6, 1e-9);
}

// Thick parts take relatively larger triangles, by the square root of their radius over
// the thinnest part's, up to thick_factor; the thinnest keeps radius_factor.
TEST(Sizing, ThickPartsTakeRelativelyLargerTriangles) {
  Tree t;
  const NodeId thin = leaf(t, Segment{{5, 0, 0}, {6, 0, 0}, {Kernel::wyvill, 0.04}});
  const NodeId mid = leaf(t, Point{{-5, 0, 0}, {Kernel::wyvill, 0.16 / 0.55}});   // a bump: 0.16 after its 0.55
  const NodeId thick = leaf(t, Point{{0, 0, -6}, {Kernel::wyvill, 4.0 / 0.55}});
  root_over(t, Sum{}, {thin, mid, thick});
  SizingSettings set;
  set.radius_factor = 1.5;
  set.thick_factor = 2.0;
  set.max_size = 100.0;
  const SizingField f(t, t.root(), set);
  EXPECT_NEAR(f({5.5, 0, 0}), 1.5 * 0.04, 1e-12);
  EXPECT_NEAR(f({-5, 0, 0}), 1.5 * 0.16 * 2.0, 1e-9);        // sqrt(0.16 / 0.04) = 2
  EXPECT_NEAR(f({0, 0, -6}), 1.5 * 4.0 * 2.0, 1e-9);         // sqrt(100) capped at 2
}

// The bound is the distance to a surface point, so never below the true distance; on a
// union of spheres the gradient points straight at the nearer one and the bound is tight.
TEST(Fidelity, DistanceBoundIsAnUpperBoundAndTightOnSpheres) {
  Tree t;
  const NodeId a = leaf(t, Point{{0, 0, 0}, {Kernel::wyvill, 1.0}});
  const NodeId b = leaf(t, Point{{1.5, 0, 0}, {Kernel::wyvill, 1.0}});
  root_over(t, Union{}, {a, b});
  const auto field = [&](vec3 p) { return evaluate(t, t.root(), p); };
  const auto value = [&](vec3 p) { return evaluate(t, t.root(), p).value; };
  Pcg32 rng(3);
  for (int i = 0; i < 500; ++i) {
    const vec3 p{rng.uniform(-1.3, 2.8), rng.uniform(-1.3, 1.3), rng.uniform(-1.3, 1.3)};
    const double da = glm::length(p) - 1.0, db = glm::length(p - vec3(1.5, 0, 0)) - 1.0;
    // Outside both, the nearer sphere; inside, the way out of the union is through the
    // surface of the one sphere that holds p, or further.
    const double exact = (da > 0 && db > 0) ? std::min(da, db) : 0.0;
    const double bound = surface_distance_bound(field, value, p, 10.0);
    ASSERT_GE(bound, exact - 1e-12) << i;
    if (da > 0 && db > 0) {
      ASSERT_LE(bound, exact * 1.011 + 1e-12) << i;
    }
  }
}

// The fidelity report's distances against surfaces whose true distance is known.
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
