#pragma once
// Shared checks of the pattern tests: a pattern's copies, and where scattered copies sit.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "reef/compiler/compile.hpp"
#include "reef/eval/evaluate.hpp"
#include "support/spec_helpers.hpp"

namespace reef::test {

// The copies a pattern node placed, in its order.
inline std::vector<compiler::Feature> copies(const compiler::CompiledSpec& c) { return of_kind(c, "pattern_copy"); }

// Where a scattered copy meets the surface it was placed on: its position, moved back out by its inset.
inline vec3 surface_point(const compiler::Feature& f) { return f.position + f.depth * f.direction; }

// Scattered copies as asked: each meets the surface of `on`, sunk to a depth within `inset`,
// and no two meet it closer than `spacing`. The surface points, for further checks.
inline std::vector<vec3> expect_scattered(const compiler::CompiledSpec& c, NodeId on,
                                          const std::vector<compiler::Feature>& placed,
                                          std::pair<double, double> inset, double spacing) {
  std::vector<vec3> surface;
  for (const compiler::Feature& f : placed) surface.push_back(surface_point(f));
  for (std::size_t i = 0; i < placed.size(); ++i) {
    EXPECT_NEAR(evaluate(c.tree, on, surface[i]).value, kIso, 1e-5) << i;
    EXPECT_GE(placed[i].depth, inset.first) << i;
    EXPECT_LE(placed[i].depth, inset.second) << i;
    for (std::size_t j = i + 1; j < placed.size(); ++j) EXPECT_GE(glm::length(surface[i] - surface[j]), spacing) << i << ", " << j;
  }
  return surface;
}

}  // namespace reef::test
