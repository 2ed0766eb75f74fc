#include "reef/mesh/value_cache.hpp"

#include <gtest/gtest.h>

#include "reef/attr/random.hpp"

namespace reef {
namespace {

// Repeats are answered from the cache, every answer is the function's own, and a point
// never asked before (the origin among them: an empty slot holds no point) is computed.
TEST(ValueCache, AnswersRepeatsAndNeverAnythingElse) {
  ValueCache cache(4);  // 16 slots: collisions are certain
  int computed = 0;
  const auto f = [&](vec3 p) {
    ++computed;
    return p.x + 10 * p.y + 100 * p.z;
  };
  EXPECT_EQ(cache.get(vec3(0.0), f), 0.0);
  EXPECT_EQ(computed, 1);
  EXPECT_EQ(cache.get(vec3(0.0), f), 0.0);
  EXPECT_EQ(computed, 1);
  Pcg32 rng(3);
  std::vector<vec3> points;
  for (int i = 0; i < 200; ++i) points.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
  // Cycling through more points than slots evicts each before it comes back: every
  // answer is still right.
  for (int round = 0; round < 3; ++round)
    for (const vec3& p : points) ASSERT_EQ(cache.get(p, f), p.x + 10 * p.y + 100 * p.z);
  // A point asked again at once is answered from its slot.
  computed = 0;
  for (const vec3& p : points) {
    ASSERT_EQ(cache.get(p, f), cache.get(p, f));
  }
  EXPECT_EQ(computed, 200);
  const vec3 last = points.back();
  ValueCache off(0);
  computed = 0;
  off.get(last, f);
  off.get(last, f);
  EXPECT_EQ(computed, 2);
}

}  // namespace
}  // namespace reef
