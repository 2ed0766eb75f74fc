// Pattern options against their trivial alternative: each test shows that the option
// changes the copies.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "lower/surface_scatter.hpp"
#include "reef/attr/random.hpp"
#include "reef/eval/evaluate.hpp"

namespace reef::compiler {
namespace {

CompiledSpec compile_text(const std::string& text) {
  LoadedSpec s = load_spec_text(text, "p.yaml");
  for (const auto& d : s.diagnostics.list()) ADD_FAILURE() << format_diagnostic(d, DiagnosticFormat::text);
  EXPECT_TRUE(s.spec);
  return s.spec ? std::move(*s.spec) : CompiledSpec{};
}

std::vector<Feature> copies(const CompiledSpec& c) {
  std::vector<Feature> out;
  for (const Feature& f : c.features)
    if (f.kind == "pattern_copy") out.push_back(f);
  return out;
}

const std::string kHead = "version: 1\nseed: 5\nscene:\n";
const std::string kSegment = "    child: {kind: segment, a: [0, 0, 0], b: [0, 0.4, 0], radius: 0.05}\n";

std::string scatter(const std::string& extra) {
  return kHead + "  - kind: scatter\n    spacing: 0.6\n    on: {kind: point, radius: 2}\n" + extra + kSegment;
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
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const vec3 surface = placed[i].position + placed[i].depth * placed[i].direction;
    EXPECT_NEAR(evaluate(c.tree, on, surface).value, kIso, 1e-5) << i;
    EXPECT_GE(placed[i].depth, 0.05);
    EXPECT_LE(placed[i].depth, 0.1);
    for (std::size_t j = i + 1; j < placed.size(); ++j)
      EXPECT_GE(glm::length(surface - (placed[j].position + placed[j].depth * placed[j].direction)), 0.6);
  }
  // count takes the grid's first copies, from the bottom up.
  const auto ten = copies(compile_text(scatter("    method: grid\n    count: 10\n")));
  ASSERT_EQ(ten.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k)
    EXPECT_NEAR(glm::length(ten[k].position - (placed[k].position + placed[k].depth * placed[k].direction)), 0.0, 1e-12) << k;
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
  const LoadedSpec s = load_spec_text(kHead + "  - {kind: scatter, method: grid, spacing: 0.01, on: {kind: point, radius: 2}, "
                                              "child: {kind: point, radius: 0.1}}\n",
                                      "p.yaml");
  ASSERT_FALSE(s.spec);
  EXPECT_EQ(s.diagnostics.list().front().pointer, "/scene/0/spacing");
  EXPECT_NE(s.diagnostics.list().front().message.find("starts"), std::string::npos) << s.diagnostics.list().front().message;
}

}  // namespace
}  // namespace reef::compiler
