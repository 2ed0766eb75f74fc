// Features on nodes: carried to world space by the warps above them (features_in_world),
// each onto the place its node's surface went, not left where it was made.
#include <gtest/gtest.h>

#include <cmath>

#include "reef/eval/evaluate.hpp"
#include "reef/eval/features.hpp"
#include "support/helpers.hpp"

namespace reef {
namespace {

NodeId add(Tree& t, NodeData data, std::vector<NodeId> children = {}, std::vector<NodeFeature> features = {}) {
  Node n;
  n.data = std::move(data);
  n.children = std::move(children);
  n.features = std::move(features);
  const NodeId id = t.add(std::move(n));
  t.finalise(id);
  return id;
}

// A sphere of radius r at `centre` with a feature on its surface along `normal` (and a
// second one a step further along it), under one warp and, over that, a rotation with a
// uniform scale (which keeps normals normal).
struct Warped {
  Tree tree;
  NodeFeature made;  // where the sphere's node has it
  NodeFeature world, further;
};
Warped sphere_under(NodeData warp, vec3 centre, double r, vec3 normal) {
  Warped w;
  w.made = {"mark", 3, centre + r * normal, normal, r};
  const NodeFeature step{"step", 0, w.made.position + 1e-3 * normal, normal};
  const NodeId ball = add(w.tree, Point{centre, {Kernel::wyvill, r}}, {}, {w.made, step});
  const NodeId warped = add(w.tree, std::move(warp), {ball});
  w.tree.set_root(add(w.tree, Affine::compose({1, 2, 3}, {10, 40, 0}, vec3(1.5)), {warped}));
  const std::vector<NodeFeature> all = features_in_world(w.tree, w.tree.root());
  EXPECT_EQ(all.size(), 2u);
  if (all.size() == 2) w.world = all[0], w.further = all[1];
  return w;
}

// The carried feature lies on the warped surface, its direction where the warp takes its
// own (towards the second feature) and, where the warp keeps angles, the surface's normal
// there; the place it was made is off that surface.
void expect_on_warped_surface(const Warped& w, bool keeps_normal) {
  const FieldSample at = evaluate(w.tree, w.world.position);
  EXPECT_NEAR(at.value, kIso, 1e-9);
  EXPECT_GT(glm::dot(w.world.direction, glm::normalize(w.further.position - w.world.position)), 1 - 1e-6);
  if (keeps_normal) {
    EXPECT_GT(glm::dot(w.world.direction, -glm::normalize(at.gradient)), 1 - 1e-8);
  }
  EXPECT_GT(std::abs(evaluate(w.tree, w.made.position).value - kIso), 0.1);
  EXPECT_GT(glm::length(w.world.position - w.made.position), 1.0);
  EXPECT_LT(glm::dot(w.world.direction, w.made.direction), 0.99);
  EXPECT_EQ(w.world.kind, "mark");
  EXPECT_EQ(w.world.group, 3);
  EXPECT_EQ(w.world.radius, w.made.radius);
}

TEST(FeaturesInWorld, APointsFeatureUnderABendAndATransformLandsOnTheBentSurface) {
  // 90 degrees over y in [0, 4]; the sphere's top on the axis, where the bend turns rigidly.
  const Warped w = sphere_under(Bend{kPi / 2 / 4, 0, 0, 4}, {0, 2, 0}, 0.6, {0, 1, 0});
  expect_on_warped_surface(w, true);
}

TEST(FeaturesInWorld, UnderATwist) {
  const Warped w = sphere_under(Twist{0.4}, {1, 2, 0}, 0.5, {1, 0, 0});
  expect_on_warped_surface(w, true);
}

TEST(FeaturesInWorld, UnderATaper) {
  // Off the axis the taper shears: the surface's normal stays up, the direction leans out.
  const Warped w = sphere_under(Taper{0.3}, {1, 2, 0}, 0.5, {0, 1, 0});
  expect_on_warped_surface(w, false);
}

TEST(FeaturesInWorld, AffineMapsDirectionsExactly) {
  Tree t;
  const NodeFeature made{"mark", 0, {1, 0, 0}, glm::normalize(vec3(1, 1, 0))};
  const NodeId p = add(t, Point{{0, 0, 0}, {Kernel::wyvill, 1}}, {}, {made});
  const Affine a = Affine::compose({0, 5, 0}, {0, 0, 90}, {2, 1, 1});
  t.set_root(add(t, a, {p}));
  const NodeFeature f = features_in_world(t, t.root()).at(0);
  EXPECT_NEAR(glm::length(f.position - vec3(0, 7, 0)), 0.0, 1e-12);
  // (1, 1, 0) scaled to (2, 1, 0), then turned a quarter about z.
  EXPECT_NEAR(glm::length(f.direction - glm::normalize(vec3(-1, 2, 0))), 0.0, 1e-12);
}

// A warp's own features are in its output's space; a node two parents share gives its
// features once; the order is post-order (children first, in order); no direction stays none.
TEST(FeaturesInWorld, OwnFeaturesSharedNodesAndOrder) {
  Tree t;
  const NodeId a = add(t, Point{{0, 0, 0}, {Kernel::wyvill, 1}}, {}, {{"a", 0, {0, 1, 0}, {0, 0, 0}}});
  const NodeId b = add(t, Point{{3, 0, 0}, {Kernel::wyvill, 1}}, {}, {{"b", 0, {3, 1, 0}, {0, 1, 0}}});
  const NodeId both = add(t, Union{}, {a, b, a}, {{"union", 0, {1, 1, 1}, {0, 1, 0}}});
  const NodeId moved = add(t, Affine::compose({10, 0, 0}, {0, 0, 0}, vec3(1)), {both}, {{"own", 0, {0, 2, 0}, {1, 0, 0}}});
  t.set_root(add(t, Bend{0.1, 0, 0, 1}, {moved}));
  const std::vector<NodeFeature> f = features_in_world(t, moved);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].kind, "a");
  EXPECT_EQ(f[1].kind, "b");
  EXPECT_EQ(f[2].kind, "union");
  EXPECT_EQ(f[3].kind, "own");
  EXPECT_EQ(f[0].position, vec3(10, 1, 0));
  EXPECT_EQ(f[0].direction, vec3(0.0));
  EXPECT_EQ(f[2].position, vec3(11, 1, 1));
  EXPECT_EQ(f[3].position, vec3(0, 2, 0));  // not moved by its own node
  // From the root, the bend above moves them all; the direction of "a" stays none.
  const std::vector<NodeFeature> g = features_in_world(t, t.root());
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[0].direction, vec3(0.0));
  for (std::size_t i = 0; i < 4; ++i) EXPECT_GT(glm::length(g[i].position - f[i].position), 1e-3) << i;
}

}  // namespace
}  // namespace reef
