#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/eval/evaluate.hpp"
#include "support/helpers.hpp"

namespace reef::compiler {
namespace {

CompiledSpec compile_text(const std::string& text) {
  LoadedSpec s = load_spec_text(text, "t.yaml");
  for (const auto& d : s.diagnostics.list()) ADD_FAILURE() << format_diagnostic(d, DiagnosticFormat::text);
  EXPECT_TRUE(s.spec);
  return s.spec ? std::move(*s.spec) : CompiledSpec{};
}

std::vector<Feature> of_kind(const CompiledSpec& c, const std::string& kind) {
  std::vector<Feature> out;
  for (const Feature& f : c.features)
    if (f.kind == kind) out.push_back(f);
  return out;
}

NodeId find_origin(const Tree& t, const std::string& origin) {
  for (NodeId i = 0; i < t.size(); ++i)
    if (t.node(i).origin == origin) return i;
  ADD_FAILURE() << "no node from " << origin;
  return 0;
}

TEST(Dermasterias, ArmCountAndAnglesEqualTheSpec) {
  const CompiledSpec regular = compile_text("version: 1\nscene:\n  - kind: dermasterias_imbricata\n    arms: {count: 7}\n");
  const auto arms = of_kind(regular, "arm");
  ASSERT_EQ(arms.size(), 7u);
  for (std::size_t i = 0; i < arms.size(); ++i) {
    EXPECT_NEAR(arms[i].angle_degrees, 360.0 * double(i) / 7.0, 1e-9);
    // The tip lies along the arm's direction, beyond the disk.
    const double azimuth = std::atan2(arms[i].position.z, arms[i].position.x) * 180 / kPi;
    EXPECT_NEAR(std::remainder(azimuth - arms[i].angle_degrees, 360.0), 0.0, 1e-6);
  }
  const CompiledSpec measured = compile_text(
      "version: 1\nscene:\n  - kind: dermasterias_imbricata\n    arms: {count: 5, angles: [0, 70, 150, 215, 290], "
      "lengths: [9, 10, 11, 10, 9.5]}\n");
  const auto m = of_kind(measured, "arm");
  ASSERT_EQ(m.size(), 5u);
  const double want[] = {0, 70, 150, 215, 290}, len[] = {9, 10, 11, 10, 9.5};
  for (int i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(m[static_cast<std::size_t>(i)].angle_degrees, want[i]);
    EXPECT_NEAR(m[static_cast<std::size_t>(i)].length, len[i], 1e-12);
  }
}

TEST(Dermasterias, BumpCountFollowsTheDensity) {
  // Within 15% of density x covered area, and twice the density gives about twice the bumps.
  auto count = [](double density) {
    const CompiledSpec c = compile_text("version: 1\nscene:\n  - kind: dermasterias_imbricata\n    bumps: {density: " +
                                        std::to_string(density) + "}\n");
    double area = 0;
    std::size_t n = 0;
    for (const Feature& f : c.features)
      if (f.kind == "bump") {
        area += f.area;
        ++n;
      }
    return std::pair{n, area};
  };
  const auto [n1, a1] = count(1.5);
  EXPECT_NEAR(double(n1), 1.5 * a1, 0.15 * 1.5 * a1);
  const auto [n2, a2] = count(3.0);
  EXPECT_NEAR(double(n2), 3.0 * a2, 0.15 * 3.0 * a2);
  EXPECT_NEAR(double(n2) / double(n1), 2.0, 0.3);
}

TEST(Dermasterias, BumpsSitOnTheSurfaceOrInsideIt) {
  const CompiledSpec c = compile_text("version: 1\nscene:\n  - kind: dermasterias_imbricata\n");
  const NodeId body = find_origin(c.tree, "/scene/0/body");
  int visible = 0, hidden = 0;
  for (const Feature& b : of_kind(c, "bump")) {
    // The surface point the bump was pushed in from lies on the smooth body within 1e-6.
    const vec3 surface = b.position + b.depth * b.direction;
    ASSERT_LT(std::abs(evaluate(c.tree, body, surface).value - kIso), 1e-6);
    if (b.depth >= b.radius) {
      // Pushed deeper than its radius: the whole bump is inside the body.
      EXPECT_GE(evaluate(c.tree, body, b.position + b.radius * b.direction).value, kIso - 1e-9);
      ++hidden;
    } else {
      ++visible;
    }
  }
  EXPECT_GT(visible, 50);
  EXPECT_GT(hidden, 5);
}

TEST(Dermasterias, BumpColoursComeFromThePalette) {
  const CompiledSpec c = compile_text("version: 1\nscene:\n  - kind: dermasterias_imbricata\n    colours: {palette: ['#112233', '#445566']}\n");
  std::set<std::string> seen;
  for (NodeId i = 0; i < c.tree.size(); ++i) {
    const Node& n = c.tree.node(i);
    if (n.origin.find("/bumps/grid/") == std::string::npos || !std::holds_alternative<Point>(n.data)) continue;
    ASSERT_TRUE(n.colour);
    seen.insert(colour_to_hex(*n.colour));
  }
  EXPECT_EQ(seen, (std::set<std::string>{"#112233", "#445566"}));
}

TEST(Dermasterias, SeedsGiveAFamilyOfStars) {
  const std::string spec = "scene:\n  - kind: dermasterias_imbricata\n    arms: {length: {min: 8, max: 12}}\n";
  const std::string a = dump_tree(compile_text("version: 1\nseed: 1\n" + spec));
  EXPECT_EQ(a, dump_tree(compile_text("version: 1\nseed: 1\n" + spec)));
  const CompiledSpec s2 = compile_text("version: 1\nseed: 2\n" + spec);
  EXPECT_NE(a, dump_tree(s2));
  std::set<double> lengths;
  for (int seed = 1; seed <= 6; ++seed) {
    const CompiledSpec s = compile_text("version: 1\nseed: " + std::to_string(seed) + "\n" + spec);
    const auto arms = of_kind(s, "arm");
    ASSERT_FALSE(arms.empty());
    EXPECT_GE(arms[0].length, 8.0);
    EXPECT_LE(arms[0].length, 12.0);
    lengths.insert(arms[0].length);
  }
  EXPECT_EQ(lengths.size(), 6u);
}

TEST(Dermasterias, SmoothVariantHasAFewBumpsAtTheCentre) {
  const CompiledSpec c = compile_text(
      "version: 1\nscene:\n  - kind: dermasterias_imbricata\n    arms: {bend: 12}\n    bumps: {layout: centre, count: 10}\n");
  const auto bumps = of_kind(c, "bump");
  EXPECT_EQ(bumps.size(), 10u);
  for (const Feature& b : bumps) EXPECT_LT(std::hypot(b.position.x, b.position.z), 4.0);
}

TEST(Dermasterias, BumpsNeverBlendWithTheNeighbouringArm) {
  // The star's top node: disk, five arms, then a bump group per arm. Each bump group is in
  // one group with its own arm and the disk, never with another arm.
  const CompiledSpec c = compile_text("version: 1\nscene:\n  - kind: dermasterias_imbricata\n");
  const NodeId top = find_origin(c.tree, "/scene/0");
  const Node& node = c.tree.node(top);
  const auto* cb = std::get_if<ControlledBlend>(&node.data);
  ASSERT_TRUE(cb);
  ASSERT_EQ(node.children.size(), 11u);
  std::set<std::vector<std::uint32_t>> groups(cb->groups.begin(), cb->groups.end());
  for (std::uint32_t i = 0; i < 5; ++i) {
    EXPECT_TRUE(groups.count({0, 1 + i, 6 + i})) << i;                  // disk, arm, its bumps
    EXPECT_TRUE(groups.count({0, std::min(1 + i, 1 + (i + 1) % 5), std::max(1 + i, 1 + (i + 1) % 5)})) << i;  // the web
  }
  EXPECT_EQ(groups.size(), 10u);
  // Where a bump group reaches into the next arm, the field is below the plain sum.
  Pcg32 rng(47);
  int differ = 0, met = 0;
  for (int k = 0; k < 200000 && differ < 50; ++k) {
    const vec3 p = test::random_point(rng, c.tree.bounds());
    std::vector<double> f(node.children.size());
    double sum = 0;
    for (std::size_t j = 0; j < f.size(); ++j) sum += f[j] = evaluate(c.tree, node.children[j], p).value;
    bool meets = false;
    for (std::size_t i = 0; i < 5; ++i) meets = meets || (f[6 + i] > 0.05 && f[1 + (i + 1) % 5] > 0.05);
    if (!meets) continue;
    ++met;
    const double v = evaluate(c.tree, top, p).value;
    EXPECT_LE(v, sum + 1e-12);
    if (sum - v > 0.05) ++differ;
  }
  EXPECT_GT(met, 0);
  EXPECT_GE(differ, 50);
}

TEST(Dermasterias, BadShapesAreSemanticErrors) {
  const LoadedSpec s = load_spec_text(
      "version: 1\nscene:\n  - kind: dermasterias_imbricata\n    arms: {count: 5, angles: [0, 90], tip_radius: 3, base_radius: 2}\n",
      "t.yaml");
  EXPECT_FALSE(s.spec);
  std::set<std::string> pointers;
  for (const auto& d : s.diagnostics.list()) pointers.insert(d.pointer);
  EXPECT_TRUE(pointers.count("/scene/0/arms/angles"));
  EXPECT_TRUE(pointers.count("/scene/0/arms/tip_radius"));
}

}  // namespace
}  // namespace reef::compiler
