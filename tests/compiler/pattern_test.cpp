// Pattern nodes: the copies they expand into, where those copies go, how they vary and
// join, and the errors past their limits.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <set>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/eval/evaluate.hpp"
#include "support/helpers.hpp"
#include "support/pattern_helpers.hpp"
#include "support/spec_helpers.hpp"

namespace reef::compiler {
namespace {

using test::compile_text;
using test::copies;
using test::of_kind;

std::vector<Diagnostic> errors_of(const std::string& text) {
  const LoadedSpec s = load_spec_text(text, "p.yaml");
  EXPECT_FALSE(s.spec);
  return s.diagnostics.list();
}

const std::string kHead = "version: 1\nseed: 5\nscene:\n";

TEST(Pattern, RingPlacesItsCountAroundTheAxisFacingOut) {
  const CompiledSpec c = compile_text(kHead +
      "  - kind: ring\n    count: 7\n    radius: 3\n    axis: [0, 0, 1]\n    centre: [1, 2, 3]\n"
      "    child: {kind: segment, a: [0, 0, 0], b: [1, 0, 0], radius: 0.2}\n");
  const auto placed = copies(c);
  ASSERT_EQ(placed.size(), 7u);
  ASSERT_EQ(of_kind(c, NodeKind::k_segment).size(), 7u);
  std::set<long> angles;
  for (const Feature& f : placed) {
    const vec3 r = f.position - vec3(1, 2, 3);
    EXPECT_NEAR(r.z, 0.0, 1e-12);              // in the plane across the axis
    EXPECT_NEAR(glm::length(r), 3.0, 1e-12);   // at the radius
    EXPECT_NEAR(glm::dot(glm::normalize(r), f.direction), 1.0, 1e-12);
    angles.insert(std::lround(std::atan2(r.y, r.x) * 180 / kPi * 7 / 360.0 * 100));
  }
  EXPECT_EQ(angles.size(), 7u);
  // The template's +x end of each copy lies farther out: the copy turned with the ring.
  for (const Feature& f : placed) {
    const vec3 outer = f.position + f.direction;
    EXPECT_GT(evaluate(c.tree, outer).value, 0.5);
  }
}

TEST(Pattern, GridCopiesAreSpacedAsAsked) {
  const CompiledSpec c = compile_text(kHead +
      "  - kind: grid\n    counts: [4, 1, 3]\n    spacing: [2, 0, 1.5]\n    join: sum\n"
      "    child: {kind: point, radius: 0.4}\n");
  const auto placed = copies(c);
  ASSERT_EQ(placed.size(), 12u);
  double nearest = 1e9;
  vec3 mean(0.0);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    mean += placed[i].position / 12.0;
    for (std::size_t j = i + 1; j < placed.size(); ++j)
      nearest = std::min(nearest, glm::length(placed[i].position - placed[j].position));
  }
  EXPECT_NEAR(nearest, 1.5, 1e-12);
  EXPECT_NEAR(glm::length(mean), 0.0, 1e-12);  // centred
  EXPECT_EQ(kind_of(c.tree.node(c.items[0].root).data), NodeKind::k_sum);
}

const std::string kScatter =
    "  - kind: scatter\n    spacing: 0.5\n    inset: [0.05, 0.15]\n    join: controlled\n"
    "    onto: {kind: point, radius: RADIUS}\n"
    "    child: {kind: cone, a: [0, 0, 0], b: [0, 1, 0], radius_a: 0.08, radius_b: 0.02}\n";

std::string scatter_on(double radius) {
  std::string s = kScatter;
  s.replace(s.find("RADIUS"), 6, format_number(radius));
  return kHead + s;
}

TEST(Pattern, ScatteredCopiesSitOnTheSurfaceNeverCloserThanTheSpacing) {
  const CompiledSpec c = compile_text(scatter_on(2));
  const auto placed = copies(c);
  ASSERT_GT(placed.size(), 40u);
  const NodeId on = c.tree.node(c.items[0].root).children[0];
  for (const vec3& surface : test::expect_scattered(c, on, placed, {0.05, 0.15}, 0.5))
    EXPECT_NEAR(glm::length(surface), 2.0, 1e-3);
}

TEST(Pattern, ScatterFillsUntilThereIsNoMoreRoom) {
  // As many as fit: a sphere with four times the area holds about four times the copies.
  const double small = double(copies(compile_text(scatter_on(1.5))).size());
  const double large = double(copies(compile_text(scatter_on(3))).size());
  EXPECT_GT(large, 3.0 * small);
  EXPECT_LT(large, 5.0 * small);
}

TEST(Pattern, ControlledJoinBlendsCopiesWithTheBaseNeverWithEachOther) {
  // Thick copies closer than their supports reach, so that neighbours overlap.
  const CompiledSpec c = compile_text(kHead +
      "  - kind: scatter\n    spacing: 0.3\n    join: controlled\n    onto: {kind: point, radius: 1.5}\n"
      "    child: {kind: cone, a: [0, 0, 0], b: [0, 1, 0], radius_a: 0.15, radius_b: 0.05}\n");
  const Node& top = c.tree.node(c.items[0].root);
  ASSERT_EQ(kind_of(top.data), NodeKind::k_sum);
  const NodeId base = top.children[0];
  const Node& spines = c.tree.node(top.children[1]);
  ASSERT_EQ(kind_of(spines.data), NodeKind::k_union);
  Pcg32 rng(7);
  int two = 0;
  const auto placed = copies(c);
  for (int i = 0; i < 20000; ++i) {
    const Feature& near = placed[rng.below(static_cast<std::uint32_t>(placed.size()))];
    const vec3 p = near.position + vec3(rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4));
    double sum = 0, best = 0;
    int reached = 0;
    for (NodeId s : spines.children) {
      const double f = evaluate(c.tree, s, p).value;
      sum += f;
      best = std::max(best, f);
      reached += f > 0.01;
    }
    const double v = evaluate(c.tree, c.items[0].root, p).value;
    EXPECT_NEAR(v, evaluate(c.tree, base, p).value + best, 1e-12);
    if (reached >= 2) {
      ++two;
      EXPECT_LT(v, evaluate(c.tree, base, p).value + sum - 0.005);
    }
  }
  EXPECT_GT(two, 10);
}

TEST(Pattern, RangesDrawPerCopyWithinTheirBounds) {
  const std::string spec = kHead +
      "  - kind: ring\n    count: 12\n    radius: 4\n"
      "    child: {kind: point, radius: 0.5}\n    vary:\n      - {field: /radius, min: 0.3, max: 0.9}\n";
  const CompiledSpec c = compile_text(spec);
  std::set<double> radii;
  for (NodeId id : of_kind(c, NodeKind::k_point)) {
    const double r = std::get<Point>(c.tree.node(id).data).shape.radius;
    EXPECT_GE(r, 0.3);
    EXPECT_LE(r, 0.9);
    radii.insert(r);
  }
  EXPECT_EQ(radii.size(), 12u);
  EXPECT_EQ(dump_tree(c), dump_tree(compile_text(spec)));
  std::string other = spec;
  other.replace(other.find("seed: 5"), 7, "seed: 6");
  EXPECT_NE(dump_tree(c), dump_tree(compile_text(other)));
}

TEST(Pattern, NoiseVariesSmoothlyOverTheCopies) {
  // Coherent noise: neighbouring copies differ less than copies far apart.
  const CompiledSpec c = compile_text(kHead +
      "  - kind: grid\n    counts: [40, 1, 1]\n    spacing: [0.1, 0, 0]\n"
      "    child: {kind: point, radius: 0.5}\n    vary:\n      - {field: /radius, noise: 0.3, frequency: 0.4}\n");
  std::vector<double> r;
  for (NodeId id : of_kind(c, NodeKind::k_point)) r.push_back(std::get<Point>(c.tree.node(id).data).shape.radius);
  ASSERT_EQ(r.size(), 40u);
  double near = 0, spread = 0;
  for (std::size_t i = 1; i < r.size(); ++i) near = std::max(near, std::abs(r[i] - r[i - 1]));
  spread = *std::max_element(r.begin(), r.end()) - *std::min_element(r.begin(), r.end());
  EXPECT_GT(spread, 0.05);
  EXPECT_LT(near, spread / 4);
}

TEST(Pattern, CopiesHaveTheirOwnIds) {
  const CompiledSpec c = compile_text(kHead +
      "  - kind: ring\n    name: spokes\n    count: 3\n    radius: 2\n    child: {kind: point, radius: 0.5}\n");
  const std::string dump = dump_tree(c);
  for (const char* id : {"\"spokes/copies/0\"", "\"spokes/copies/2/child\""}) EXPECT_NE(dump.find(id), std::string::npos) << id;
}

TEST(Pattern, ErrorsNameWhereAndWhat) {
  auto first = [](const std::string& text) {
    const auto list = errors_of(text);
    return list.empty() ? Diagnostic{} : list.front();
  };
  // Zero copies: out of the schema's range.
  EXPECT_EQ(first(kHead + "  - {kind: ring, count: 0, radius: 1, child: {kind: point, radius: 0.5}}\n").pointer, "/scene/0/count");
  // Past the primitive limit.
  const Diagnostic many = first(kHead + "  - {kind: grid, counts: [100, 100, 10], child: {kind: point, radius: 0.5}}\n");
  EXPECT_EQ(many.code, DiagnosticCode::limit);
  EXPECT_NE(many.message.find("more than 20000 copies"), std::string::npos) << many.message;
  // A varied field that is no number, and a range outside the field's own.
  EXPECT_EQ(first(kHead + "  - {kind: ring, count: 3, radius: 1, child: {kind: point, radius: 0.5}, vary: [{field: /kernel, min: 1, max: 2}]}\n").pointer,
            "/scene/0/vary/0/field");
  const Diagnostic negative =
      first(kHead + "  - {kind: ring, count: 3, radius: 1, child: {kind: point, radius: 0.5}, vary: [{field: /radius, min: -1, max: 2}]}\n");
  EXPECT_EQ(negative.pointer, "/scene/0/vary/0");
  EXPECT_EQ(negative.position.line, 4);
  // A target with no surface, and a spacing larger than the target.
  EXPECT_EQ(first(kHead + "  - {kind: scatter, spacing: 0.2, onto: {kind: difference, children: [{kind: point, radius: 1}, {kind: point, radius: 2}]}, "
                          "child: {kind: point, radius: 0.1}}\n").pointer,
            "/scene/0/onto");
  EXPECT_EQ(first(kHead + "  - {kind: scatter, spacing: 50, onto: {kind: point, radius: 1}, child: {kind: point, radius: 0.1}}\n").pointer,
            "/scene/0/spacing");
  EXPECT_EQ(first(kHead + "  - {kind: scatter, spacing: 1, count: 500, onto: {kind: point, radius: 1}, child: {kind: point, radius: 0.1}}\n").pointer,
            "/scene/0/count");
}

}  // namespace
}  // namespace reef::compiler

namespace reef::compiler {
namespace {

std::string disk_crown(double rim, const std::string& cycles, const std::string& extra = "") {
  return "version: 1\nseed: 5\nscene:\n  - kind: phyllotaxis\n    profile: [[" + format_number(rim) +
         ", 1], [0.3, 1]]\n    cycles: " + cycles + "\n    size: 0.15\n" + extra +
         "    child: {kind: cone, a: [0, 0, 0], b: [0, 1, 0], radius_a: 0.1, radius_b: 0.03}\n";
}

std::map<int, int> per_cycle(const CompiledSpec& c) {
  std::map<int, int> out;
  for (const Feature& f : copies(c)) ++out[f.group];
  return out;
}

TEST(PhyllotaxisPattern, FixedCyclesHoldWhatWasAskedNeverColliding) {
  const CompiledSpec c = compile_text(disk_crown(2, "[30, 20, 12, 6]"));
  EXPECT_EQ(per_cycle(c), (std::map<int, int>{{0, 30}, {1, 20}, {2, 12}, {3, 6}}));
  const auto placed = copies(c);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    EXPECT_NEAR(placed[i].position.y, 1.0, 1e-12);
    EXPECT_NEAR(placed[i].direction.y, 1.0, 1e-12);  // turned along the top's normal
    for (std::size_t j = i + 1; j < placed.size(); ++j)
      EXPECT_GE(glm::length(placed[i].position - placed[j].position), 0.3 - 1e-9) << i << " " << j;
  }
  // The first copies follow the divergence angle exactly: 0, 137.5, 275 degrees.
  for (int k = 0; k < 3; ++k) {
    const double a = std::fmod(std::atan2(placed[k].position.z, placed[k].position.x) * 180 / kPi + 360, 360);
    EXPECT_NEAR(a, std::fmod(137.5 * k, 360.0), 1e-9);
  }
}

TEST(PhyllotaxisPattern, FillAddsRingsUntilThereIsNoMoreRoom) {
  const auto small = per_cycle(compile_text(disk_crown(1.5, "fill")));
  const auto large = per_cycle(compile_text(disk_crown(2.5, "fill")));
  EXPECT_GT(small.size(), 2u);           // the counts emerge, ring after ring
  EXPECT_GT(large.size(), small.size());
  int n_small = 0, n_large = 0;
  for (auto [cycle, n] : small) n_small += n;
  for (auto [cycle, n] : large) n_large += n;
  EXPECT_GT(n_large, 2 * n_small);
  // Outer rings hold more than inner ones, as on a disk they must.
  EXPECT_GT(large.begin()->second, large.rbegin()->second);
}

TEST(PhyllotaxisPattern, SizesVaryByCycle) {
  const CompiledSpec c = compile_text(disk_crown(2, "[20, 10]", "    cycle_scale: [1.5, 0.5]\n"));
  std::set<long> scales;
  for (NodeId i = 0; i < c.tree.size(); ++i) {
    const Node& n = c.tree.node(i);
    if (n.origin.find("/copies/") == std::string::npos || n.origin.find("child") != std::string::npos) continue;
    if (const auto* a = std::get_if<Affine>(&n.data)) scales.insert(std::lround(100 * glm::length(vec3(a->forward[0]))));
  }
  EXPECT_EQ(scales, (std::set<long>{50, 150}));
}

TEST(PhyllotaxisPattern, OnANodeCopiesSitOnItsSurfaceAlongTheNormal) {
  const CompiledSpec c = compile_text(
      "version: 1\nscene:\n  - kind: phyllotaxis\n    join: controlled\n    onto: {kind: point, radius: 2}\n"
      "    span: [0.1, 0.9]\n    size: 0.3\n    child: {kind: point, radius: 0.2}\n");
  const auto placed = copies(c);
  ASSERT_GT(placed.size(), 20u);
  for (const Feature& f : placed) {
    EXPECT_NEAR(glm::length(f.position), 2.0, 1e-3);
    EXPECT_NEAR(glm::dot(f.direction, glm::normalize(f.position)), 1.0, 1e-3);
  }
}

TEST(PhyllotaxisPattern, ACycleThatCannotFitIsAnError) {
  const auto list = errors_of(disk_crown(1, "[200]"));
  ASSERT_FALSE(list.empty());
  EXPECT_EQ(list.front().pointer, "/scene/0/cycles");
  EXPECT_NE(list.front().message.find("cycle 1 still needs"), std::string::npos) << list.front().message;
  EXPECT_EQ(errors_of("version: 1\nscene:\n  - {kind: phyllotaxis, size: 1, child: {kind: point, radius: 0.2}}\n").front().pointer,
            "/scene/0");
}

double radial(const Feature& f) { return std::hypot(f.position.x, f.position.z); }

TEST(PhyllotaxisPattern, IrregularityMovesCopiesOffTheirPhyllotacticPlaces) {
  const auto even = copies(compile_text(disk_crown(2, "[30, 20, 12, 6]")));
  const auto noisy = copies(compile_text(disk_crown(2, "[30, 20, 12, 6]", "    irregularity: 0.8\n")));
  ASSERT_EQ(even.size(), noisy.size());
  int moved = 0;
  double largest = 0;
  for (std::size_t i = 0; i < even.size(); ++i) {
    const double d = glm::length(even[i].position - noisy[i].position);
    moved += d > 1e-3;
    largest = std::max(largest, d);
  }
  std::cout << "irregularity 0.8: " << moved << " of " << even.size() << " copies moved, at most " << largest << "\n";
  EXPECT_GT(moved, static_cast<int>(even.size()) / 2);
  // Irregular, and still never closer than their sizes.
  for (std::size_t i = 0; i < noisy.size(); ++i)
    for (std::size_t j = i + 1; j < noisy.size(); ++j)
      EXPECT_GE(glm::length(noisy[i].position - noisy[j].position), 0.3 - 1e-9) << i << " " << j;
  // Without it, the rings are exact circles: each cycle at one radius.
  std::map<int, std::set<long>> rings;
  for (const Feature& f : even) rings[f.group].insert(std::lround(1e6 * radial(f)));
  std::map<int, std::set<long>> noisy_rings;
  for (const Feature& f : noisy) noisy_rings[f.group].insert(std::lround(1e6 * radial(f)));
  EXPECT_EQ(rings[0].size(), 1u);
  EXPECT_GT(noisy_rings[0].size(), 10u);
}

TEST(PhyllotaxisPattern, SpanLimitsWherePlacementGoesOnTheCurve) {
  // The curve runs from radius 2 inward to 0.3, 1.7 long.
  const auto whole = copies(compile_text(disk_crown(2, "fill")));
  const auto outer = copies(compile_text(disk_crown(2, "fill", "    span: [0, 0.5]\n")));
  const auto inner = copies(compile_text(disk_crown(2, "fill", "    span: [0.4, 1]\n")));
  double whole_min = 9, outer_min = 9, inner_max = 0;
  for (const Feature& f : whole) whole_min = std::min(whole_min, radial(f));
  for (const Feature& f : outer) outer_min = std::min(outer_min, radial(f));
  for (const Feature& f : inner) inner_max = std::max(inner_max, radial(f));
  std::cout << "span: whole " << whole.size() << " copies down to r " << whole_min << ", [0, 0.5] " << outer.size()
            << " down to " << outer_min << ", [0.4, 1] " << inner.size() << " up to " << inner_max << "\n";
  // No copy reaches past the span's end (0.85 along: radius 1.15), the first ring sits at its start.
  EXPECT_GE(outer_min, 2 - 0.85 + 0.15 - 1e-9);
  EXPECT_LT(whole_min, outer_min - 0.3);
  EXPECT_LT(outer.size(), whole.size());
  EXPECT_NEAR(inner_max, 2 - 0.4 * 1.7, 1e-9);
  EXPECT_LT(inner.size(), whole.size());
}

TEST(PhyllotaxisPattern, EpsilonIsTheStepAlongTheCurveOnceADiameterStepStillCollides) {
  // A flat top, then a corner and a vertical side: the ring a diameter past the corner
  // still collides with the last ring on the top, and epsilon decides how far on it goes.
  auto fill = [](double epsilon) {
    return copies(compile_text("version: 1\nseed: 5\nscene:\n  - kind: phyllotaxis\n    profile: [[2, 1], [1, 1], [1, -1]]\n"
                               "    cycles: fill\n    size: 0.15\n    epsilon: " + format_number(epsilon) +
                               "\n    child: {kind: point, radius: 0.1}\n"));
  };
  const auto fine = fill(0.05), coarse = fill(2);
  int moved = 0;
  for (std::size_t i = 0; i < std::min(fine.size(), coarse.size()); ++i)
    moved += glm::length(fine[i].position - coarse[i].position) > 1e-6;
  std::cout << "epsilon 0.05: " << fine.size() << " copies, epsilon 2: " << coarse.size() << ", " << moved << " placed elsewhere\n";
  EXPECT_GT(fine.size(), coarse.size());  // small steps waste less of the curve
  EXPECT_GT(moved, 10);
  for (const auto* placed : {&fine, &coarse})
    for (std::size_t i = 0; i < placed->size(); ++i)
      for (std::size_t j = i + 1; j < placed->size(); ++j)
        ASSERT_GE(glm::length((*placed)[i].position - (*placed)[j].position), 0.3 - 1e-9) << i << " " << j;
}

}  // namespace
}  // namespace reef::compiler
