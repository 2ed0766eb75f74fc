#include <gtest/gtest.h>

#include "reef/eval/evaluate.hpp"
#include "support/helpers.hpp"

namespace reef {
namespace {

TEST(Ricci, MatchesTheReferenceValues) {
  const std::vector<FieldSample> f{{0.3, vec3(0)}, {0.6, vec3(0)}};
  EXPECT_NEAR(combine(RicciBlend{2.0}, f).value, 0.670820, 1e-6);
  EXPECT_NEAR(combine(RicciBlend{16.0}, f).value, 0.600, 1e-3);
  EXPECT_NEAR(combine(RicciBlend{1.0}, f).value, combine(Sum{}, f).value, 1e-12);
}

TEST(Ricci, GradientFollowsTheChainRule) {
  const std::vector<FieldSample> f{{0.3, vec3(1, 0, 0)}, {0.6, vec3(0, 2, 0)}};
  const FieldSample r = combine(RicciBlend{3.0}, f);
  const double F = r.value;
  // grad F = F^(1-n) sum f_i^(n-1) grad f_i
  const vec3 expect = std::pow(F, -2.0) * (0.09 * vec3(1, 0, 0) + 0.36 * vec3(0, 2, 0));
  EXPECT_NEAR(glm::length(r.gradient - expect), 0.0, 1e-12);
}

TEST(Csg, UnionIntersectionAndDifferenceSelectTheRightChild) {
  const std::vector<FieldSample> f{{0.3, vec3(1, 0, 0)}, {0.7, vec3(0, 1, 0)}};
  EXPECT_EQ(combine(Union{}, f).child, 1u);
  EXPECT_EQ(combine(Intersection{}, f).child, 0u);
  const Selected d = combine(Difference{}, f);
  EXPECT_NEAR(d.sample.value, 0.3, 1e-12);  // min(0.3, 1 - 0.7)
  const std::vector<FieldSample> g{{0.8, vec3(1, 0, 0)}, {0.9, vec3(0, 1, 0)}};
  const Selected e = combine(Difference{}, g);
  EXPECT_EQ(e.child, 1u);
  EXPECT_NEAR(e.sample.value, 0.1, 1e-12);
  EXPECT_EQ(e.sample.gradient, vec3(0, -1, 0));
}

TEST(Csg, DifferenceClampsASubtrahendAboveOne) {
  const std::vector<FieldSample> f{{0.9, vec3(0)}, {1.7, vec3(0, 1, 0)}};
  const Selected d = combine(Difference{}, f);
  EXPECT_GE(d.sample.value, 0.0);
  EXPECT_EQ(d.sample.value, 0.0);
}

Tree two_spheres(NodeData op) {
  Tree t;
  Node a, b, top;
  a.data = Point{{-0.5, 0, 0}, {Kernel::wyvill, 0.6}};
  a.colour = Colour{1, 0, 0};
  b.data = Point{{0.5, 0, 0}, {Kernel::wyvill, 0.6}};
  b.colour = Colour{0, 0, 1};
  top.data = std::move(op);
  top.children = {t.add(a), t.add(b)};
  t.set_root(t.add(top));
  t.finalise();
  return t;
}

TEST(Csg, DifferenceSignsInsideAndOutside) {
  const Tree t = two_spheres(Difference{});
  EXPECT_GT(evaluate(t, {-0.9, 0, 0}).value, 0.5);  // in A, outside B
  EXPECT_LT(evaluate(t, {0.5, 0, 0}).value, 0.5);   // inside B: removed
  EXPECT_LT(evaluate(t, {-3, 0, 0}).value, 0.5);    // outside both
}

TEST(Colour, BlendsByFieldWeight) {
  const Tree sum = two_spheres(Sum{});
  const Colour mid = colour_at(sum, {0, 0, 0});
  EXPECT_NEAR(mid.r, 0.5, 1e-9);
  EXPECT_NEAR(mid.b, 0.5, 1e-9);
  const Colour left = colour_at(sum, {-0.9, 0, 0});
  EXPECT_GT(left.r, left.b);
  const Tree ricci = two_spheres(RicciBlend{4.0});
  const Colour l4 = colour_at(ricci, {-0.3, 0, 0});
  const Colour l1 = colour_at(sum, {-0.3, 0, 0});
  EXPECT_GT(l4.r, l1.r);  // f^n weights favour the stronger child more
  const Tree uni = two_spheres(Union{});
  EXPECT_EQ(colour_at(uni, {-0.2, 0, 0}), (Colour{1, 0, 0}));
  EXPECT_EQ(colour_at(uni, {0.2, 0, 0}), (Colour{0, 0, 1}));
}

TEST(Operators, GradientsMatchCentralDifferences) {
  Pcg32 rng(3);
  for (NodeData op : {NodeData{Sum{}}, NodeData{RicciBlend{3}}, NodeData{Union{}}, NodeData{Intersection{}},
                      NodeData{Difference{}}}) {
    const Tree t = two_spheres(op);
    int checked = 0;
    for (int i = 0; i < 500; ++i) {
      const vec3 p = test::random_point(rng, t.bounds());
      const FieldSample s = evaluate(t, p);
      if (s.value <= 1e-3 || s.value >= 0.99) continue;
      // Skip points next to the selection switch of CSG, where F has a crease.
      const double fa = evaluate(t, t.node(t.root()).children[0], p).value;
      const double fb = evaluate(t, t.node(t.root()).children[1], p).value;
      if (std::abs(fa - fb) < 1e-3 || std::abs(fa - (1 - fb)) < 1e-3) continue;
      const vec3 g = test::numeric_gradient([&](vec3 q) { return evaluate(t, q).value; }, p);
      EXPECT_NEAR(glm::length(s.gradient - g), 0.0, 1e-4 * (1 + glm::length(g)));
      ++checked;
    }
    EXPECT_GT(checked, 20);
  }
}

}  // namespace
}  // namespace reef
