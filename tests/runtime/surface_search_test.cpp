#include "reef/search/surface_search.hpp"

#include <gtest/gtest.h>

#include "reef/eval/evaluate.hpp"

namespace reef {
namespace {

TEST(SurfaceSearch, FindsTheSphereFromInsideAndOutside) {
  Tree t;
  Node n;
  n.data = Point{{0, 0, 0}, {Kernel::wyvill, 1.0}};
  t.set_root(t.add(n));
  t.finalise();
  const FieldFunction f = [&](vec3 p) { return evaluate(t, p); };
  SurfaceSearchSettings s;
  s.step = 0.1;
  for (vec3 start : {vec3(0.2, 0.1, 0), vec3(1.5, 0.3, -0.2), vec3(0, 0.9, 0)}) {
    const auto hit = find_surface(f, start, s);
    ASSERT_TRUE(hit);
    EXPECT_LT(std::abs(evaluate(t, hit->point).value - kIso), 1e-6);
    EXPECT_NEAR(glm::length(hit->point), 1.0, 1e-5);
    EXPECT_NEAR(glm::dot(hit->normal, glm::normalize(hit->point)), 1.0, 1e-6);
    EXPECT_NEAR(glm::dot(hit->normal, hit->tangent), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(glm::cross(hit->normal, hit->tangent) - hit->bitangent), 0.0, 1e-9);
  }
}

TEST(SurfaceSearch, FallsBackWhereTheGradientVanishes) {
  Tree t;
  Node n;
  n.data = Point{{0, 0, 0}, {Kernel::wyvill, 1.0}};
  t.set_root(t.add(n));
  t.finalise();
  const FieldFunction f = [&](vec3 p) { return evaluate(t, p); };
  SurfaceSearchSettings s;
  s.step = 0.1;
  s.fallback_direction = {0, 1, 0};
  // On the skeleton the gradient is zero: walk the fallback direction outward.
  const auto from_centre = find_surface(f, {0, 0, 0}, s);
  ASSERT_TRUE(from_centre);
  EXPECT_NEAR(from_centre->point.y, 1.0, 1e-5);
  // Beyond the support the field is flat zero: walk against the fallback, inward.
  const auto from_above = find_surface(f, {0, 4, 0}, s);
  ASSERT_TRUE(from_above);
  EXPECT_NEAR(from_above->point.y, 1.0, 1e-5);
}

TEST(SurfaceSearch, ReportsNoSurface) {
  const FieldFunction empty = [](vec3) { return FieldSample{}; };
  SurfaceSearchSettings s;
  s.max_steps = 50;
  EXPECT_FALSE(find_surface(empty, {0, 0, 0}, s));
}

}  // namespace
}  // namespace reef
