// Pattern options against their trivial alternative: each test shows that the option
// changes the copies (orient, start_angle, centre, method, seed, count, join, divergence).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "lower/surface_scatter.hpp"
#include "reef/attr/random.hpp"
#include "reef/eval/evaluate.hpp"
#include "support/pattern_helpers.hpp"

namespace reef::compiler {
namespace {

using test::compile_text;
using test::copies;
using test::surface_point;

// Each copy's turn: the linear part of the transform that places it, in copy order.
std::vector<mat3> turns(const CompiledSpec& c) {
  static const std::regex copy_node(".*/copies/[0-9]+");
  std::vector<mat3> out;
  for (NodeId i = 0; i < c.tree.size(); ++i) {
    const Node& n = c.tree.node(i);
    if (const auto* a = std::get_if<Affine>(&n.data); a && std::regex_match(n.origin, copy_node)) out.push_back(mat3(a->forward));
  }
  return out;
}

const std::string kHead = "version: 1\nseed: 5\nscene:\n";
// Segments along +y, so a turn shows as the way their axis points.
const std::string kSegment = "    child: {kind: segment, a: [0, 0, 0], b: [0, 0.4, 0], radius: 0.05}\n";

std::string scatter(const std::string& extra) {
  return kHead + "  - kind: scatter\n    spacing: 0.6\n    onto: {kind: point, radius: 2}\n" + extra + kSegment;
}

TEST(PatternOptions, ScatterOrientTurnsTheAxisOntoTheNormalOrKeepsIt) {
  for (const bool orient : {true, false}) {
    const CompiledSpec c = compile_text(scatter(std::string("    orient: ") + (orient ? "true" : "false") + "\n"));
    const auto placed = copies(c);
    const auto turn = turns(c);
    ASSERT_EQ(turn.size(), placed.size());
    ASSERT_GT(placed.size(), 20u);
    int off_vertical = 0;
    for (std::size_t k = 0; k < placed.size(); ++k) {
      const vec3 axis = glm::normalize(turn[k] * vec3(0, 1, 0));
      if (orient) {
        EXPECT_NEAR(glm::dot(axis, placed[k].direction), 1.0, 1e-9) << k;  // along the outward normal
      } else {
        EXPECT_NEAR(glm::length(turn[k] * vec3(0, 1, 0) - vec3(0, 1, 0)), 0.0, 1e-12) << k;  // the template's own axis
      }
      off_vertical += placed[k].direction.y < 0.5;
    }
    EXPECT_GT(off_vertical, 10);  // where the two differ: normals far from +y
  }
}

TEST(PatternOptions, ScatterGridPlacesTheSameStartsWhateverTheSeed) {
  // grid: the paper's grid of points moved onto the surface. Its copies are as far apart
  // and as much on the surface as the darts', but a seed moves none of them; the darts
  // move with the seed, and the two sets differ.
  auto positions = [](const std::string& spec) {
    std::set<std::array<long, 3>> out;
    for (const Feature& f : copies(compile_text(spec)))
      out.insert({std::lround(f.position.x * 1e6), std::lround(f.position.y * 1e6), std::lround(f.position.z * 1e6)});
    return out;
  };
  const std::string grid = scatter("    method: grid\n"), darts = scatter("");
  std::string grid6 = grid, darts6 = darts;
  grid6.replace(grid6.find("seed: 5"), 7, "seed: 6");
  darts6.replace(darts6.find("seed: 5"), 7, "seed: 6");
  EXPECT_EQ(positions(grid), positions(grid6));
  EXPECT_NE(positions(darts), positions(darts6));
  EXPECT_NE(positions(grid), positions(darts));

  const CompiledSpec c = compile_text(scatter("    method: grid\n    inset: [0.05, 0.1]\n"));
  const auto placed = copies(c);
  ASSERT_GT(placed.size(), 40u);
  const NodeId on = c.tree.node(c.items[0].root).children[0];
  test::expect_scattered(c, on, placed, {0.05, 0.1}, 0.6);
  // count takes the grid's first copies, from the bottom up.
  const auto ten = copies(compile_text(scatter("    method: grid\n    count: 10\n")));
  ASSERT_EQ(ten.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k)
    EXPECT_NEAR(glm::length(ten[k].position - surface_point(placed[k])), 0.0, 1e-12) << k;
}

TEST(SurfaceScatter, RoomIsTheLeastOverEveryKeptCopyWhateverTheCells) {
  // The star's bumps shrink by the room left among every bump already kept; the hash
  // grid must give that minimum exactly, for cells smaller or larger than the reach.
  for (const double cell : {0.05, 0.3, 2.0}) {
    SurfaceScatter s([](vec3) { return FieldSample{}; }, {}, cell);
    std::vector<std::pair<vec3, double>> kept;
    Pcg32 rng(3);
    for (int k = 0; k < 400; ++k) {
      const vec3 p{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
      const double radius = rng.uniform(0.05, 0.4), spacing = rng.uniform(0.8, 1.3);
      double brute = radius;
      for (const auto& [q, r] : kept) brute = std::min(brute, glm::length(p - q) / spacing - r);
      ASSERT_EQ(s.room(p, radius, spacing), brute) << cell << " " << k;
      if (brute > 0.02) {
        s.keep(p, brute);
        kept.emplace_back(p, brute);
      }
    }
    EXPECT_GT(kept.size(), 50u);
  }
}

TEST(PatternOptions, AGridTooFineForItsTargetIsAnError) {
  const LoadedSpec s = load_spec_text(kHead + "  - {kind: scatter, method: grid, spacing: 0.01, onto: {kind: point, radius: 2}, "
                                              "child: {kind: point, radius: 0.1}}\n",
                                      "p.yaml");
  ASSERT_FALSE(s.spec);
  EXPECT_EQ(s.diagnostics.list().front().pointer, "/scene/0/spacing");
  EXPECT_NE(s.diagnostics.list().front().message.find("starts"), std::string::npos) << s.diagnostics.list().front().message;
}

TEST(PatternOptions, ScatterCountAndSeedChangeTheCopies) {
  const auto all = copies(compile_text(scatter("")));
  EXPECT_GT(all.size(), 12u);
  EXPECT_EQ(copies(compile_text(scatter("    count: 12\n"))).size(), 12u);
  // The pattern's own seed, mixed with the spec's: another seed, other copies.
  const auto reseeded = copies(compile_text(scatter("    seed: 9\n")));
  ASSERT_FALSE(reseeded.empty());
  EXPECT_NE(reseeded[0].position, all[0].position);
}

TEST(PatternOptions, RingOrientAndStartAngle) {
  const std::string ring = kHead + "  - kind: ring\n    count: 4\n    radius: 3\n";
  // orient: false only moves the copies; each keeps the template's +y axis.
  for (const mat3& t : turns(compile_text(ring + "    orient: false\n" + kSegment))) EXPECT_EQ(t, mat3(1.0));
  std::set<long> turned;
  for (const mat3& t : turns(compile_text(ring + kSegment))) turned.insert(std::lround(100 * (t * vec3(1, 0, 0)).x));
  EXPECT_GT(turned.size(), 1u);
  // start_angle: the first copy sits that far round the axis from where it sits by default.
  const vec3 first = copies(compile_text(ring + kSegment))[0].position;
  const vec3 started = copies(compile_text(ring + "    start_angle: 30\n" + kSegment))[0].position;
  EXPECT_NEAR(std::acos(glm::dot(first, started) / 9.0) * 180 / kPi, 30.0, 1e-9);
}

TEST(PatternOptions, GridCentreMovesTheCopies) {
  const std::string grid = kHead + "  - kind: grid\n    counts: [3, 2, 2]\n    child: {kind: point, radius: 0.3}\n";
  vec3 mean(0.0);
  for (const Feature& f : copies(compile_text(grid + "    centre: [1, -2, 4]\n"))) mean += f.position / 12.0;
  EXPECT_NEAR(glm::length(mean - vec3(1, -2, 4)), 0.0, 1e-12);
}

TEST(PatternOptions, SumBlendsTheCopiesUnionDoesNot) {
  // Two copies closer than their supports: between them the sum exceeds either field.
  const std::string grid = kHead + "  - kind: grid\n    counts: [2, 1, 1]\n    spacing: [1, 1, 1]\n    child: {kind: point, radius: 0.5}\n";
  const CompiledSpec sum = compile_text(grid + "    join: sum\n"), join_union = compile_text(grid + "    join: union\n");
  const double f_sum = evaluate(sum.tree, vec3(0.0)).value, f_union = evaluate(join_union.tree, vec3(0.0)).value;
  EXPECT_GT(f_sum, f_union + 0.05);
  EXPECT_NEAR(f_sum, 2 * f_union, 1e-12);
}

TEST(PatternOptions, PhyllotaxisOrientAndGoldenAngle) {
  const std::string crown = kHead + "  - kind: phyllotaxis\n    profile: [[2, 0], [2, 2]]\n    cycles: [8, 8]\n    size: 0.3\n";
  // On a cylinder's side the normal is horizontal: orient turns +y out, orient: false keeps it up.
  for (const mat3& t : turns(compile_text(crown + kSegment))) EXPECT_NEAR((t * vec3(0, 1, 0)).y, 0.0, 1e-9);
  for (const mat3& t : turns(compile_text(crown + "    orient: false\n" + kSegment))) EXPECT_EQ(t * vec3(0, 1, 0), vec3(0, 1, 0));
  // golden: the exact 137.50776... degrees between successive copies, not 137.5.
  const auto golden = copies(compile_text(crown + "    divergence_angle: golden\n" + kSegment));
  const auto plain = copies(compile_text(crown + kSegment));
  const double a = std::atan2(golden[1].position.z, golden[1].position.x) * 180 / kPi;
  const double b = std::atan2(plain[1].position.z, plain[1].position.x) * 180 / kPi;
  EXPECT_NEAR(a, 180.0 * (3.0 - std::sqrt(5.0)), 1e-9);
  EXPECT_NEAR(b, 137.5, 1e-9);
}

}  // namespace
}  // namespace reef::compiler
