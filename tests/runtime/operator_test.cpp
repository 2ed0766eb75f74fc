#include <gtest/gtest.h>

#include "reef/eval/evaluate.hpp"
#include "reef/eval/flat_field.hpp"
#include "support/helpers.hpp"

namespace reef {
namespace {

TEST(Ricci, MatchesTheReferenceValues) {
  const std::vector<FieldSample> f{{0.3, vec3(0)}, {0.6, vec3(0)}};
  EXPECT_NEAR(combine<FieldSample>(RicciBlend{2.0}, f).field.value, 0.670820, 1e-6);
  EXPECT_NEAR(combine<FieldSample>(RicciBlend{16.0}, f).field.value, 0.600, 1e-3);
  EXPECT_NEAR(combine<FieldSample>(RicciBlend{1.0}, f).field.value, combine<FieldSample>(Sum{}, f).field.value, 1e-12);
}

TEST(Ricci, GradientFollowsTheChainRule) {
  const std::vector<FieldSample> f{{0.3, vec3(1, 0, 0)}, {0.6, vec3(0, 2, 0)}};
  const FieldSample r = combine<FieldSample>(RicciBlend{3.0}, f).field;
  const double F = r.value;
  // grad F = F^(1-n) sum f_i^(n-1) grad f_i
  const vec3 expect = std::pow(F, -2.0) * (0.09 * vec3(1, 0, 0) + 0.36 * vec3(0, 2, 0));
  EXPECT_NEAR(glm::length(r.gradient - expect), 0.0, 1e-12);
}

TEST(Ricci, ANegativeExponentIsASmoothIntersection) {
  // (0.3^-8 + 0.6^-8)^(-1/8) = 0.3 (1 + 2^-8)^(-1/8): just under the smaller field, and
  // the min as n -> -inf; zero wherever a child is zero.
  const std::vector<FieldSample> f{{0.3, vec3(0)}, {0.6, vec3(0)}};
  EXPECT_NEAR(combine<FieldSample>(RicciBlend{-8.0}, f).field.value, 0.3 * std::pow(1.0 + std::pow(2.0, -8.0), -1.0 / 8.0), 1e-12);
  EXPECT_NEAR(combine<FieldSample>(RicciBlend{-200.0}, f).field.value, 0.3, 1e-4);
  const std::vector<FieldSample> outside{{0.0, vec3(0)}, {0.9, vec3(1, 0, 0)}};
  EXPECT_EQ(combine<FieldSample>(RicciBlend{-8.0}, outside).field.value, 0.0);
  EXPECT_EQ(combine<FieldSample>(RicciBlend{2.0}, outside).field.value, 0.9);
  // In a tree: the children's common box, and the flat field (the mesher's) agrees.
  Tree tree;
  Node a, b, r;
  a.data = Point{{0, 0, 0}, {Kernel::wyvill, 1.0}};
  b.data = Point{{1.5, 0, 0}, {Kernel::wyvill, 1.0}};
  const NodeId ia = tree.add(a), ib = tree.add(b);
  r.data = RicciBlend{-8.0};
  r.children = {ia, ib};
  tree.set_root(tree.add(r));
  tree.finalise();
  const Box common = tree.node(ia).bounds.intersected(tree.node(ib).bounds);
  EXPECT_EQ(tree.bounds().lo, common.lo);
  EXPECT_EQ(tree.bounds().hi, common.hi);
  const FlatField flat(tree, tree.root());
  Box both = tree.node(ia).bounds;
  both.expand(tree.node(ib).bounds);
  Pcg32 rng(5);
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const vec3 p = test::random_point(rng, both);
    const FieldSample t = evaluate(tree, p);
    EXPECT_LE(t.value, std::min(evaluate(tree, ia, p).value, evaluate(tree, ib, p).value) + 1e-15);
    ASSERT_EQ(flat.value(p), t.value) << i;
    ASSERT_EQ(flat.sample(p).value, t.value) << i;
    ASSERT_NEAR(glm::length(flat.sample(p).gradient - t.gradient), 0.0, 1e-12);
    inside += t.value > kIso ? 1 : 0;
  }
  EXPECT_GT(inside, 10);
  EXPECT_EQ(evaluate(tree, {-0.8, 0, 0}).value, 0.0);  // inside a, outside b's support
}

TEST(Csg, UnionIntersectionAndDifferenceSelectTheRightChild) {
  const std::vector<FieldSample> f{{0.3, vec3(1, 0, 0)}, {0.7, vec3(0, 1, 0)}};
  EXPECT_EQ(combine<FieldSample>(Union{}, f).winner, 1u);
  EXPECT_EQ(combine<FieldSample>(Intersection{}, f).winner, 0u);
  const Combined<FieldSample> d = combine<FieldSample>(Difference{}, f);
  EXPECT_NEAR(d.field.value, 0.3, 1e-12);  // min(0.3, 1 - 0.7)
  const std::vector<FieldSample> g{{0.8, vec3(1, 0, 0)}, {0.9, vec3(0, 1, 0)}};
  const Combined<FieldSample> e = combine<FieldSample>(Difference{}, g);
  EXPECT_EQ(e.winner, 1u);
  EXPECT_NEAR(e.field.value, 0.1, 1e-12);
  EXPECT_EQ(e.field.gradient, vec3(0, -1, 0));
}

TEST(Csg, DifferenceClampsASubtrahendAboveOne) {
  const std::vector<FieldSample> f{{0.9, vec3(0)}, {1.7, vec3(0, 1, 0)}};
  const Combined<FieldSample> d = combine<FieldSample>(Difference{}, f);
  EXPECT_GE(d.field.value, 0.0);
  EXPECT_EQ(d.field.value, 0.0);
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

// What each combiner declares of a zero child (a grid leaves out the zero ones where it
// may): the same value without it where it says so, and a different one where it says not.
TEST(Operators, IgnoresZeroChildrenOnlyWhereTheyChangeNothing) {
  Pcg32 rng(17);
  auto check = [&](const auto& op, std::vector<double> kept, std::vector<double> with_zeros, const char* name) {
    const double a = combine<double>(op, std::span<const double>(kept)).field;
    const double b = combine<double>(op, std::span<const double>(with_zeros)).field;
    if (ignores_zero_children(op)) EXPECT_EQ(a, b) << name;
    else EXPECT_NE(a, b) << name;
  };
  for (int i = 0; i < 100; ++i) {
    const double x = rng.uniform(0.05, 1.5), y = rng.uniform(0.05, 1.5);
    check(Sum{}, {x, y}, {0.0, x, 0.0, y}, "sum");
    check(Union{}, {x, y}, {x, 0.0, y}, "union");
    check(RicciBlend{2.0}, {x, y}, {x, 0.0, y, 0.0}, "ricci 2");
    check(RicciBlend{-2.0}, {x, y}, {x, 0.0, y}, "ricci -2");
    check(Intersection{}, {x, y}, {x, y, 0.0}, "intersection");
    // A sum above 2T, less a zero subtrahend, is capped at 2T.
    check(Difference{}, {2.0 + x}, {2.0 + x, 0.0}, "difference");
    // A chain 0-1-2 whose middle child is zero blends like its ends with no edge.
    ControlledBlend chain{{{0, 1}, {1, 2}}, {}}, apart{{}, {}};
    ASSERT_TRUE(chain.prepare(3));
    ASSERT_TRUE(apart.prepare(2));
    EXPECT_EQ(combine<double>(chain, std::vector<double>{x, 0.0, y}).field, combine<double>(apart, std::vector<double>{x, y}).field);
    EXPECT_TRUE(ignores_zero_children(chain));
  }
  // Precise contact: a zero pressed child still takes its partner's bulge.
  check(PreciseContact{0.5, true}, {0.3}, {0.0, 0.3}, "precise contact");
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
  ControlledBlend cb;
  cb.edges = {{0, 1}};
  cb.prepare(2);
  for (NodeData op : {NodeData{Sum{}}, NodeData{RicciBlend{3}}, NodeData{Union{}}, NodeData{Intersection{}},
                      NodeData{Difference{}}, NodeData{cb}, NodeData{PreciseContact{0.2}}}) {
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
      // ... and next to the contact term's kinks (f = T, f = T - w).
      bool kink = false;
      for (double f : {fa, fb}) kink = kink || std::abs(f - kIso) < 1e-3 || std::abs(f - (kIso - 0.2)) < 1e-3;
      if (kink) continue;
      const vec3 g = test::numeric_gradient([&](vec3 q) { return evaluate(t, q).value; }, p);
      EXPECT_NEAR(glm::length(s.gradient - g), 0.0, 1e-4 * (1 + glm::length(g)));
      ++checked;
    }
    EXPECT_GT(checked, 20);
  }
}

}  // namespace
}  // namespace reef

namespace reef {
namespace {

// Three spheres in a row, A - B - C, with B touching both.
Tree chain(NodeData op) {
  Tree t;
  Node top;
  top.data = std::move(op);
  for (double x : {-1.0, 0.0, 1.0}) {
    Node n;
    n.data = Point{{x, 0, 0}, {Kernel::wyvill, 0.55}};
    top.children.push_back(t.add(n));
  }
  t.set_root(t.add(top));
  t.finalise();
  return t;
}

TEST(ControlledBlend, OnlyNeighboursBlend) {
  ControlledBlend cb;
  cb.edges = {{0, 1}, {1, 2}};
  cb.prepare(3);
  const Tree controlled = chain(cb);
  const Tree sum = chain(Sum{});
  const Tree uni = chain(Union{});
  // Between neighbours A and B it is their sum; C adds nothing there.
  const vec3 ab{-0.5, 0, 0};
  const double fa = evaluate(sum, sum.node(sum.root()).children[0], ab).value;
  const double fb = evaluate(sum, sum.node(sum.root()).children[1], ab).value;
  EXPECT_NEAR(evaluate(controlled, ab).value, fa + fb, 1e-12);
  // A and C are not neighbours: with B removed from the graph they join as a union.
  ControlledBlend apart;
  apart.edges = {{0, 1}};
  apart.prepare(3);
  const Tree ac = chain(apart);
  const vec3 c_side{1.2, 0, 0};
  EXPECT_NEAR(evaluate(ac, c_side).value, evaluate(uni, c_side).value, 1e-12);
}

// Three overlapping spheres in a row, each reaching its neighbours' centres.
Tree close_chain(const ControlledBlend& cb) {
  Tree t;
  Node top;
  top.data = cb;
  for (double x : {-0.6, 0.0, 0.6}) {
    Node n;
    n.data = Point{{x, 0, 0}, {Kernel::wyvill, 0.5}};
    top.children.push_back(t.add(n));
  }
  t.set_root(t.add(top));
  t.finalise();
  return t;
}

ControlledBlend graph(std::vector<std::pair<std::uint32_t, std::uint32_t>> edges, std::size_t children) {
  ControlledBlend cb;
  cb.edges = std::move(edges);
  EXPECT_TRUE(cb.prepare(children));
  return cb;
}

TEST(ControlledBlend, GroupsAreTheMaximalCliques) {
  // A triangle 0-1-2 with a tail 2-3 and a lone child 4.
  const ControlledBlend cb = graph({{0, 1}, {1, 2}, {0, 2}, {2, 3}}, 5);
  const std::vector<std::vector<std::uint32_t>> expected{{0, 1, 2}, {2, 3}, {4}};
  EXPECT_EQ(cb.groups, expected);
  EXPECT_EQ(graph({{0, 1}, {1, 2}}, 3).groups, (std::vector<std::vector<std::uint32_t>>{{0, 1}, {1, 2}}));
}

TEST(ControlledBlend, AChainNeverAddsItsEnds) {
  // Edges A-B and B-C: the value is max(A + B, B + C) wherever all three reach, never A + B + C.
  const Tree t = close_chain(graph({{0, 1}, {1, 2}}, 3));
  Pcg32 rng(41);
  int all_three = 0;
  for (int i = 0; i < 20000; ++i) {
    const vec3 p = test::random_point(rng, t.bounds());
    double f[3];
    for (int k = 0; k < 3; ++k) f[k] = evaluate(t, t.node(t.root()).children[k], p).value;
    ASSERT_NEAR(evaluate(t, p).value, std::max(f[0] + f[1], f[1] + f[2]), 1e-12);
    if (f[0] > 0.01 && f[1] > 0.01 && f[2] > 0.01) {
      ++all_three;
      EXPECT_LT(evaluate(t, p).value, f[0] + f[1] + f[2] - 0.005);
    }
  }
  EXPECT_GT(all_three, 100);
}

TEST(ControlledBlend, NoJumpAtZero) {
  // A child at zero or at 1e-9 gives values 1e-9 apart: nothing is skipped at zero.
  const ControlledBlend line = graph({{0, 1}, {1, 2}}, 3);
  std::vector<FieldSample> zero{{0.4, vec3(0)}, {0.0, vec3(0)}, {0.4, vec3(0)}};
  std::vector<FieldSample> tiny{{0.4, vec3(0)}, {1e-9, vec3(0)}, {0.4, vec3(0)}};
  EXPECT_NEAR(combine<FieldSample>(line, zero).field.value, 0.4, 1e-15);
  EXPECT_NEAR(combine<FieldSample>(line, tiny).field.value, 0.4 + 1e-9, 1e-15);
  const std::vector<double> v{0.4, 1e-9, 0.4};
  EXPECT_NEAR(combine<double>(line, v).field, 0.4 + 1e-9, 1e-15);
}

TEST(ControlledBlend, EveryEdgeIsTheSumAndNoEdgeIsTheUnion) {
  const Tree full = close_chain(graph({{0, 1}, {1, 2}, {0, 2}}, 3));
  const Tree none = close_chain(graph({}, 3));
  Tree sum = chain(Sum{}), uni = chain(Union{});
  // The same three spheres as close_chain, under Sum and Union.
  for (Tree* t : {&sum, &uni})
    for (int k = 0; k < 3; ++k) {
      Node& n = t->node(t->node(t->root()).children[static_cast<std::size_t>(k)]);
      n.data = Point{{-0.6 + 0.6 * k, 0, 0}, {Kernel::wyvill, 0.5}};
    }
  sum.finalise();
  uni.finalise();
  Pcg32 rng(43);
  for (int i = 0; i < 5000; ++i) {
    const vec3 p = test::random_point(rng, full.bounds());
    ASSERT_NEAR(evaluate(full, p).value, evaluate(sum, p).value, 1e-12);
    ASSERT_NEAR(evaluate(none, p).value, evaluate(uni, p).value, 1e-12);
  }
}

TEST(ControlledBlend, IsContinuousAcrossEverySwitchBetweenGroups) {
  // Dense lines through the chain cross the switch A + B <-> B + C and each child's
  // support border; the largest step along them stays within the field's slope times
  // the step (the slope of three Wyvill spheres of radius 0.5 is below 10).
  const Tree t = close_chain(graph({{0, 1}, {1, 2}}, 3));
  const double h = 1e-4, epsilon = 10 * h;
  int switches = 0;
  for (double y = -0.5; y <= 0.5; y += 0.125)
    for (double z = -0.25; z <= 0.25; z += 0.25) {
      int last = -1;
      double prev = evaluate(t, {-1.2, y, z}).value;
      for (double x = -1.2 + h; x <= 1.2; x += h) {
        const vec3 p{x, y, z};
        const double v = evaluate(t, p).value;
        ASSERT_LE(std::abs(v - prev), epsilon) << x << " " << y << " " << z;
        prev = v;
        double f[3];
        for (int k = 0; k < 3; ++k) f[k] = evaluate(t, t.node(t.root()).children[k], p).value;
        const int group = f[0] + f[1] >= f[1] + f[2] ? 0 : 1;
        if (last >= 0 && group != last && f[1] > 0) ++switches;
        last = group;
      }
    }
  EXPECT_GT(switches, 10);
}

// The gradient the mesher's normals come from, against central differences of the value,
// on both sides of the switch A + B <-> B + C (where the winning group changes): the
// gradient is the winning group's, not the plain sum's of all three.
TEST(ControlledBlend, GradientMatchesFiniteDifferencesOnBothSidesOfEverySwitch) {
  const Tree t = close_chain(graph({{0, 1}, {1, 2}}, 3));
  const auto value = [&](vec3 p) { return evaluate(t, p).value; };
  Pcg32 rng(47);
  int checked[2] = {0, 0}, all_three = 0;
  for (int i = 0; i < 20000; ++i) {
    const vec3 p = test::random_point(rng, t.bounds());
    double f[3];
    for (int k = 0; k < 3; ++k) f[k] = evaluate(t, t.node(t.root()).children[k], p).value;
    const double margin = (f[0] + f[1]) - (f[1] + f[2]);
    if (std::abs(margin) < 1e-3 || f[1] <= 0) continue;  // on the switch the gradient jumps
    const int group = margin > 0 ? 0 : 1;
    const vec3 analytic = evaluate(t, p).gradient, numeric = test::numeric_gradient(value, p, 1e-6);
    ASSERT_LT(glm::length(analytic - numeric), 1e-5 * std::max(1.0, glm::length(numeric)))
        << "group " << group << " at " << p.x << " " << p.y << " " << p.z;
    ++checked[group];
    if (f[0] > 0.01 && f[2] > 0.01) {
      // Where all three reach, the plain sum's gradient would add the third child's.
      ++all_three;
      vec3 sum(0.0);
      for (int k = 0; k < 3; ++k) sum += evaluate(t, t.node(t.root()).children[k], p).gradient;
      const vec3 absent = evaluate(t, t.node(t.root()).children[group == 0 ? 2 : 0], p).gradient;
      if (glm::length(absent) > 0.05) {
        EXPECT_GT(glm::length(analytic - sum), 0.5 * glm::length(absent));
      }
    }
  }
  EXPECT_GT(checked[0], 500);
  EXPECT_GT(checked[1], 500);
  EXPECT_GT(all_three, 100);  // where the plain sum's gradient would differ
}

TEST(ControlledBlend, AGraphWithTooManyGroupsIsRefused) {
  // The complement of a perfect matching on 2n vertices has 2^n maximal cliques.
  ControlledBlend cb;
  const std::uint32_t n = 13;  // 8192 groups
  for (std::uint32_t a = 0; a < 2 * n; ++a)
    for (std::uint32_t b = a + 1; b < 2 * n; ++b)
      if (b != a + n) cb.edges.emplace_back(a, b);
  EXPECT_FALSE(cb.prepare(2 * n));
}

Tree pressed_spheres(double band) {
  Tree t;
  Node top;
  top.data = PreciseContact{band};
  for (double x : {-0.4, 0.4}) {
    Node n;
    n.data = Point{{x, 0, 0}, {Kernel::wyvill, 0.6}};
    top.children.push_back(t.add(n));
  }
  t.set_root(t.add(top));
  t.finalise();
  return t;
}

TEST(PreciseContact, SurfacesMeetWithNoGapAndNoOverlap) {
  const Tree t = pressed_spheres(0.2);
  const NodeId a = t.node(t.root()).children[0], b = t.node(t.root()).children[1];
  const PreciseContact op{0.2};
  Pcg32 rng(29);
  int checked = 0;
  for (int i = 0; i < 5000; ++i) {
    const vec3 p = test::random_point(rng, t.bounds());
    const double fa = evaluate(t, a, p).value, fb = evaluate(t, b, p).value;
    if (fa <= kIso || fb <= kIso) continue;  // the interpenetration region
    // Deformed A: f_a + T - f_b, which is T exactly on the contact surface f_a = f_b,
    // above T on A's side and below it on B's side: the two never overlap.
    const double a_deformed = fa + contact_term(op, fb).value;
    const double b_deformed = fb + contact_term(op, fa).value;
    EXPECT_NEAR(a_deformed - kIso, fa - fb, 1e-12);
    EXPECT_NEAR(b_deformed - kIso, fb - fa, 1e-12);
    EXPECT_FALSE(a_deformed > kIso && b_deformed > kIso);
    ++checked;
  }
  EXPECT_GT(checked, 10);
  // On the contact plane the surface lies exactly at T: no gap.
  EXPECT_NEAR(evaluate(t, {0, 0.1, 0}).value, kIso, 1e-12);
}

TEST(PreciseContact, BulgesAroundTheContactAndIsC1AtItsBorder) {
  const PreciseContact op{0.2};
  // Continuous and with continuous slope where compression meets the bulge (a = T),
  // and zero with zero slope where the band ends (a = T - w).
  const double e = 1e-7;
  EXPECT_NEAR(contact_term(op, kIso - e).value, contact_term(op, kIso + e).value, 1e-6);
  EXPECT_NEAR(contact_term(op, kIso - e).derivative, contact_term(op, kIso + e).derivative, 1e-5);
  EXPECT_NEAR(contact_term(op, kIso - 0.2 + e).value, 0.0, 1e-9);
  EXPECT_NEAR(contact_term(op, kIso - 0.2 + e).derivative, 0.0, 1e-5);
  for (double a = kIso - 0.19; a < kIso; a += 0.01) EXPECT_GT(contact_term(op, a).value, 0.0) << a;
  // Derivative matches the value by finite differences across the band.
  for (double a = 0.31; a < 0.8; a += 0.03) {
    const double h = 1e-6;
    EXPECT_NEAR(contact_term(op, a).derivative, (contact_term(op, a + h).value - contact_term(op, a - h).value) / (2 * h), 1e-5);
  }
  // The spheres bulge: just outside the contact, beside it, the field is above the plain union.
  const Tree t = pressed_spheres(0.2);
  const NodeId a = t.node(t.root()).children[0], b = t.node(t.root()).children[1];
  int bulged = 0;
  for (double y = 0; y < 1.2; y += 0.01) {
    const vec3 beside{-0.15, y, 0};
    const double fb = evaluate(t, b, beside).value;
    if (fb <= kIso - 0.18 || fb >= kIso - 0.02) continue;  // inside B's propagation band
    EXPECT_GT(evaluate(t, beside).value, evaluate(t, a, beside).value);
    ++bulged;
  }
  EXPECT_GT(bulged, 2);
}

}  // namespace
}  // namespace reef
