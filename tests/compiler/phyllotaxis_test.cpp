#include "reef/compiler/lower/phyllotaxis.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace reef::compiler {
namespace {

PhyllotaxisSettings anemone(std::vector<int> cycles) {
  PhyllotaxisSettings s;
  s.cycles = cycles;
  for (std::size_t i = 0; i < cycles.size(); ++i) s.radii.push_back(0.1 * (1.1 - 0.25 * double(i) / double(cycles.size() - 1)));
  s.start = 1.46;
  s.end = 0.47;
  s.epsilon = 0.002;
  s.irregularity = 0.12;
  s.seed = 42;
  return s;
}

TEST(Phyllotaxis, FillsEachCycleToItsCount) {
  for (const std::vector<int>& cycles : {std::vector<int>{6, 12, 18, 36}, std::vector<int>{6, 10, 16, 32}}) {
    const PhyllotaxisResult r = place_phyllotaxis(anemone(cycles));
    ASSERT_TRUE(r.error.empty()) << r.error;
    std::vector<int> counts(cycles.size(), 0);
    for (const Placement& p : r.placements) ++counts[p.cycle];
    EXPECT_EQ(counts, cycles);
  }
}

TEST(Phyllotaxis, NoTwoOrgansOverlap) {
  const PhyllotaxisResult r = place_phyllotaxis(anemone({6, 12, 18, 36}));
  for (std::size_t i = 0; i < r.placements.size(); ++i)
    for (std::size_t j = i + 1; j < r.placements.size(); ++j) {
      const Placement &a = r.placements[i], &b = r.placements[j];
      ASSERT_GE(std::hypot(a.x - b.x, a.z - b.z), a.radius + b.radius - 1e-12) << i << " and " << j;
    }
}

TEST(Phyllotaxis, AnglesFollowTheDivergenceUnlessMoved) {
  PhyllotaxisSettings s = anemone({6, 12, 18, 36});
  s.divergence_degrees = kGoldenAngleDegrees;
  const PhyllotaxisResult r = place_phyllotaxis(s);
  int unmoved = 0;
  for (const Placement& p : r.placements) {
    // n * alpha computed afresh, never accumulated.
    EXPECT_DOUBLE_EQ(p.spiral_degrees, std::fmod(p.sequence * kGoldenAngleDegrees, 360.0));
    if (!p.moved) {
      EXPECT_DOUBLE_EQ(p.angle_degrees, p.spiral_degrees);
      ++unmoved;
    }
  }
  EXPECT_GT(unmoved, 20);
  // The outermost cycle fills first, from theta_0 = 0 at r = D.
  EXPECT_EQ(r.placements.front().cycle, 3);
  EXPECT_EQ(r.placements.front().angle_degrees, 0.0);
  EXPECT_NEAR(r.placements.front().ring_radius, s.start, s.irregularity * s.radii[3]);
}

TEST(Phyllotaxis, InnerCyclesLieInside) {
  const PhyllotaxisResult r = place_phyllotaxis(anemone({6, 12, 18, 36}));
  double inner_max = 0, outer_min = 1e9;
  for (const Placement& p : r.placements) {
    if (p.cycle == 0) inner_max = std::max(inner_max, p.ring_radius);
    if (p.cycle == 3) outer_min = std::min(outer_min, p.ring_radius);
  }
  EXPECT_LT(inner_max, outer_min);
}

TEST(Phyllotaxis, TooManyOrgansIsAClearError) {
  const PhyllotaxisResult r = place_phyllotaxis(anemone({6, 12, 18, 36, 200}));
  EXPECT_FALSE(r.error.empty());
  EXPECT_EQ(r.failure, PhyllotaxisResult::Failure::cycle_short);
  EXPECT_EQ(r.short_cycle, 4);
  EXPECT_NE(r.error.find("cycle 5 still needs"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace reef::compiler
