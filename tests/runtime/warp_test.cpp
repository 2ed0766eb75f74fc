#include <gtest/gtest.h>

#include "reef/eval/evaluate.hpp"
#include "support/helpers.hpp"

namespace reef {
namespace {

template <typename W>
void expect_inverse(const W& w, const Box& rest, double tol = 1e-9) {
  Pcg32 rng(5);
  for (int i = 0; i < 2000; ++i) {
    const vec3 p = test::random_point(rng, rest);
    const vec3 back = to_rest(w, to_world(w, p)).point;
    ASSERT_NEAR(glm::length(back - p), 0.0, tol) << p.x << "," << p.y << "," << p.z;
  }
}

TEST(Warp, BendInvertsWithinItsRange) {
  const double pi = kPi;
  // Up to 180 degrees, over [0, 2], with rigid parts before and after the range.
  for (double angle : {pi / 2, pi, -pi / 2, -pi}) {
    const Bend b{angle / 2.0, 0.0, 0.0, 2.0};
    const double limit = 1.0 / std::abs(b.rate);
    expect_inverse(b, Box{{-1, -0.5, -0.8 * limit}, {1, 2.5, 0.8 * limit}});
  }
  // At 270 degrees long rigid ends would come round onto the start of the range (the
  // shape would overlap itself in space), so the ends stay short.
  for (double angle : {1.5 * pi, -1.5 * pi}) {
    const Bend b{angle / 2.0, 0.0, 0.0, 2.0};
    const double limit = 1.0 / std::abs(b.rate);
    expect_inverse(b, Box{{-1, -0.1, -0.5 * limit}, {1, 2.1, 0.5 * limit}});
  }
}

TEST(Warp, BendOf270DegreesTurnsTheAxisThreeQuarters) {
  const Bend b{1.5 * kPi / 2.0, 0.0, 0.0, 2.0};
  EXPECT_NEAR(b.angle(), 1.5 * kPi, 1e-12);
  // The axis leaves the range pointing along the bend's direction after 270 degrees.
  const vec3 end = to_world(b, {0, 2, 0});
  const vec3 past = to_world(b, {0, 2.1, 0});
  const vec3 dir = glm::normalize(past - end);
  EXPECT_NEAR(dir.y, std::cos(1.5 * kPi), 1e-9);
  EXPECT_NEAR(dir.z, std::sin(1.5 * kPi), 1e-9);
}

TEST(Warp, TwistTaperAndAffineInvert) {
  expect_inverse(Twist{0.8}, Box{{-1, -2, -1}, {1, 2, 1}});
  expect_inverse(Taper{0.3}, Box{{-1, -1, -1}, {1, 2, 1}});
  expect_inverse(Affine::compose({1, 2, 3}, {10, 20, 30}, {1, 2, 0.5}), Box{{-1, -1, -1}, {1, 1, 1}});
}

template <typename W>
Tree warped_capsule(const W& w) {
  Tree t;
  Node leaf, top;
  leaf.data = Segment{{0, 0, 0}, {0, 2, 0}, {Kernel::wyvill, 0.3}};
  top.data = w;
  top.children = {t.add(leaf)};
  t.set_root(t.add(top));
  t.finalise();
  return t;
}

template <typename W>
void expect_gradient(const W& w) {
  const Tree t = warped_capsule(w);
  Pcg32 rng(9);
  int checked = 0;
  for (int i = 0; i < 3000 && checked < 200; ++i) {
    const vec3 p = test::random_point(rng, t.bounds());
    const FieldSample s = evaluate(t, p);
    if (s.value <= 1e-3 || s.value >= 0.99) continue;
    const vec3 g = test::numeric_gradient([&](vec3 q) { return evaluate(t, q).value; }, p);
    EXPECT_NEAR(glm::length(s.gradient - g), 0.0, 1e-4 * (1 + glm::length(g)));
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(Warp, GradientsGoThroughTheJacobian) {
  expect_gradient(Bend{kPi / 2 / 1.5, 0.25, 0.25, 1.75});
  expect_gradient(Twist{1.2});
  expect_gradient(Taper{0.4});
  expect_gradient(Affine::compose({0.5, 0, 0}, {0, 0, 40}, {1.5, 1, 0.7}));
}

template <typename W>
void expect_bounds_hold(const W& w, const Box& rest) {
  const Box b = world_bounds(w, rest);
  Pcg32 rng(13);
  for (int i = 0; i < 5000; ++i) {
    const vec3 q = to_world(w, test::random_point(rng, rest));
    ASSERT_TRUE(b.grown(1e-9).contains(q)) << q.x << "," << q.y << "," << q.z;
  }
}

TEST(Warp, DeformedBoundsHoldEveryDeformedPoint) {
  expect_bounds_hold(Bend{1.5 * kPi / 3.0, 0.5, 0.5, 3.5}, Box{{-0.5, 0, -0.5}, {0.5, 4, 0.5}});
  expect_bounds_hold(Bend{-kPi / 2, 0.0, 0.0, 1.0}, Box{{-0.2, -1, -0.3}, {0.2, 2, 0.3}});
  expect_bounds_hold(Twist{2.0}, Box{{-0.5, -1, 0.2}, {1, 1, 0.8}});
  expect_bounds_hold(Taper{0.5}, Box{{-0.5, -1, -0.5}, {0.5, 1, 0.5}});
  expect_bounds_hold(Affine::compose({0, 1, 0}, {30, 45, 60}, {2, 1, 1}), Box{{-1, -1, -1}, {1, 1, 1}});
}

TEST(Warp, WarpedFieldIsZeroOutsideItsBounds) {
  const Tree t = warped_capsule(Bend{kPi / 1.5, 0.25, 0.25, 1.75});
  Pcg32 rng(17);
  const Box box = t.bounds();
  const NodeId child = t.node(t.root()).children[0];
  for (int i = 0; i < 5000; ++i) {
    const vec3 p = test::random_point(rng, box.grown(2.0));
    if (box.contains(p)) continue;
    // Through the warp but without the root's cull: the child must give zero too.
    const vec3 q = to_rest(std::get<Bend>(t.node(t.root()).data), p).point;
    ASSERT_EQ(evaluate(t, child, q).value, 0.0);
  }
}

}  // namespace
}  // namespace reef
