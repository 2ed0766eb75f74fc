#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/eval/evaluate.hpp"
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/helpers.hpp"
#include "support/spec_helpers.hpp"

namespace reef::compiler {
namespace {

using test::compile_text;
using test::find_origin;
using test::load_example;
using test::of_kind;

// The surface crossing on the segment from `inside` (F >= T) along dir, by march and bisection.
vec3 crossing(const Tree& t, NodeId id, const vec3 inside, const vec3 dir, double step = 0.01, double limit = 10.0) {
  vec3 a = inside;
  for (double s = step; s <= limit; s += step) {
    vec3 b = inside + s * dir;
    if (evaluate(t, id, b).value < kIso) {
      for (int k = 0; k < 60; ++k) {
        const vec3 m = 0.5 * (a + b);
        (evaluate(t, id, m).value >= kIso ? a : b) = m;
      }
      return 0.5 * (a + b);
    }
    a = b;
  }
  return a;
}

// How a visible bump stands out: its top along its normal, the share its own field has in
// the winning group's field there (the share of its colour), and its relief over the
// skin around it (the median height of the surface on a ring 1.5 radii out).
struct BumpLook {
  double share = 0, relief = 0;
};
BumpLook look_of(const CompiledSpec& c, const Feature& b) {
  const Tree& t = c.tree;
  const NodeId blend = find_origin(t, "/scene/0/blend");
  NodeId own = 0;
  for (NodeId i = 0; i < t.size(); ++i)
    if (const auto* p = std::get_if<Point>(&t.node(i).data); p && p->centre == b.position) own = i;
  EXPECT_NE(own, 0u);
  const vec3 n = b.direction, base = b.position + b.depth * b.direction;
  const vec3 apex = crossing(t, t.root(), b.position, n, 0.002, 3.0);
  const Node& node = t.node(blend);
  const auto& cb = std::get<ControlledBlend>(node.data);
  std::vector<double> f(node.children.size());
  for (std::size_t j = 0; j < f.size(); ++j) f[j] = evaluate(t, node.children[j], apex).value;
  double best = -1, total = 0;
  for (const auto& g : cb.groups) {
    double s = 0;
    for (auto i : g) s += f[i];
    if (s > best) best = s, total = s;
  }
  BumpLook out;
  out.share = evaluate(t, own, apex).value / total;

  const vec3 u = glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 0, 1))), v = glm::cross(n, u);
  std::vector<double> ring;
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * kPi * k / 8;
    const vec3 foot = base + 1.5 * b.radius * (std::cos(a) * u + std::sin(a) * v) - 0.5 * n;
    ring.push_back(glm::dot(crossing(t, t.root(), foot, n, 0.002, 3.0) - base, n));
  }
  std::sort(ring.begin(), ring.end());
  out.relief = glm::dot(apex - base, n) - ring[1];
  return out;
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
  // The star's blend node: the broad disk and five arms (the body's shape), the disk's thin
  // skin, then per arm its thin skin and its bump group, then the madreporite. Each bump
  // group is in one group with its own arm's skin and the disk's, never with another arm.
  const CompiledSpec c = compile_text("version: 1\nscene:\n  - kind: dermasterias_imbricata\n");
  const NodeId top = find_origin(c.tree, "/scene/0/blend");
  const Node& node = c.tree.node(top);
  const auto* cb = std::get_if<ControlledBlend>(&node.data);
  ASSERT_TRUE(cb);
  ASSERT_EQ(node.children.size(), 18u);
  auto index = [&](const std::string& origin) {
    for (std::uint32_t j = 0; j < node.children.size(); ++j)
      if (c.tree.node(node.children[j]).origin == origin) return j;
    ADD_FAILURE() << "no child from " << origin;
    return 0u;
  };
  const std::uint32_t disk = index("/scene/0/disk/shape"), skin = index("/scene/0/disk/skin/shape");
  std::uint32_t arm[5], arm_skin[5], bumps[5];
  for (int i = 0; i < 5; ++i) {
    arm[i] = index("/scene/0/arms/arm/" + std::to_string(i) + "/place");
    arm_skin[i] = index("/scene/0/arms/arm/" + std::to_string(i) + "/skin/place");
    bumps[i] = index("/scene/0/bumps/grid/" + std::to_string(i));
  }
  auto sorted = [](std::vector<std::uint32_t> g) {
    std::sort(g.begin(), g.end());
    return g;
  };
  std::set<std::vector<std::uint32_t>> groups(cb->groups.begin(), cb->groups.end());
  for (int i = 0; i < 5; ++i) {
    EXPECT_TRUE(groups.count(sorted({skin, arm_skin[i], bumps[i]}))) << i;  // the skins of the disk and the arm, its bumps
    EXPECT_TRUE(groups.count(sorted({disk, arm[i], arm[(i + 1) % 5]}))) << i;  // the web
  }
  EXPECT_TRUE(groups.count(sorted({skin, index("/scene/0/disk/madreporite")})));
  EXPECT_EQ(groups.size(), 11u);
  // Where a bump group reaches into the next arm, the field is below the plain sum.
  Pcg32 rng(47);
  int differ = 0, met = 0;
  for (int k = 0; k < 400000 && differ < 50; ++k) {
    const vec3 p = test::random_point(rng, node.bounds);
    std::vector<double> f(node.children.size());
    double sum = 0;
    for (std::size_t j = 0; j < f.size(); ++j) sum += f[j] = evaluate(c.tree, node.children[j], p).value;
    bool meets = false;
    for (std::size_t i = 0; i < 5; ++i) meets = meets || (f[bumps[i]] > 0.05 && f[arm[(i + 1) % 5]] > 0.05);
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
  // A range upside down is an error wherever it stands, on the disk and the bumps too.
  const LoadedSpec r = load_spec_text(
      "version: 1\nscene:\n  - kind: dermasterias_imbricata\n    disk: {height: {min: 4, max: 2}}\n"
      "    bumps: {inset: {min: 1, max: 0.5}}\n",
      "t.yaml");
  EXPECT_FALSE(r.spec);
  pointers.clear();
  for (const auto& d : r.diagnostics.list()) pointers.insert(d.pointer);
  EXPECT_EQ(pointers, (std::set<std::string>{"/scene/0/disk/height", "/scene/0/bumps/inset"}));
}


// The lowest surface point above (x, z), marching up from below the substrate.
std::optional<double> underside_at(const Tree& t, double x, double z, double top) {
  for (double y = -0.5; y < top; y += 0.02)
    if (evaluate(t, t.root(), {x, y, z}).value >= kIso) {
      double lo = y - 0.02, hi = y;
      for (int k = 0; k < 40; ++k) {
        const double m = 0.5 * (lo + hi);
        (evaluate(t, t.root(), {x, m, z}).value >= kIso ? hi : lo) = m;
      }
      return hi;
    }
  return std::nullopt;
}

// Where an arm's tip starts to lift, as a distance from the centre: 55% of the way along
// the part of the arm outside the circle (0.3 disk radii) its cone starts from.
double lift_from(const std::vector<Feature>& arms, double x, double z, double disk_r) {
  const double azimuth = std::atan2(z, x) * 180 / kPi;
  const Feature* nearest = &arms[0];
  for (const Feature& a : arms)
    if (std::abs(std::remainder(azimuth - a.angle_degrees, 360.0)) < std::abs(std::remainder(azimuth - nearest->angle_degrees, 360.0)))
      nearest = &a;
  return 0.3 * disk_r + 0.55 * (nearest->length - 0.3 * disk_r);
}

TEST(Dermasterias, OralSideLiesFlatOnTheSubstrate) {
  // Columns 3 mm apart over the whole star: outside the tips' lift zones every column's
  // lowest surface point lies within a band of a tenth of the disk's height above y = 0
  // (the rounded rim included), most columns touch y = 0 itself, and nothing is below it.
  for (const char* example : {"dermasterias_imbricata.yaml", "dermasterias_imbricata_smooth.yaml", "bare"}) {
    // bare: no bumps and no madreporite, the smooth body alone
    const CompiledSpec c = std::string(example) == "bare"
                               ? compile_text("version: 1\nscene:\n  - kind: dermasterias_imbricata\n    bumps: {layout: none}\n"
                                              "    disk: {madreporite: {radius: 0}}\n")
                               : load_example(example);
    const auto arms = of_kind(c, "arm");
    const double disk_h = 3.0, disk_r = 4.0, band = 0.1 * disk_h;
    const Box box = c.tree.bounds();
    int columns = 0, touching = 0;
    double lowest = 1e9, highest = -1e9;
    for (double x = box.lo.x; x <= box.hi.x; x += 0.3)
      for (double z = box.lo.z; z <= box.hi.z; z += 0.3) {
        const auto y = underside_at(c.tree, x, z, 1.5);
        if (!y) continue;
        lowest = std::min(lowest, *y);
        if (std::hypot(x, z) >= lift_from(arms, x, z, disk_r)) continue;
        ++columns;
        highest = std::max(highest, *y);
        EXPECT_LE(*y, band) << example << " at " << x << ", " << z;
        if (*y < 0.01) ++touching;
      }
    RecordProperty(std::string(example) + "_underside_highest", std::to_string(highest));
    RecordProperty(std::string(example) + "_min_y", std::to_string(lowest));
    EXPECT_GT(columns, 400) << example;
    EXPECT_GE(lowest, -1e-6) << example;
    EXPECT_LE(lowest, 1e-3) << example;
    EXPECT_GT(touching, 0.7 * columns) << example << ": " << touching << " of " << columns;
  }
}

TEST(Dermasterias, TheDiskIsHighAndTheTipsLift) {
  const CompiledSpec c = load_example("dermasterias_imbricata.yaml");
  // The disk's top stands at least its height above the substrate; the tips rise off it.
  const vec3 top = crossing(c.tree, c.tree.root(), {0, 0.5, 0}, {0, 1, 0});
  EXPECT_GE(top.y, 3.0);
  EXPECT_LE(top.y, 4.0);
  for (const Feature& a : of_kind(c, "arm")) {
    const double x = a.position.x, z = a.position.z;
    const auto y = underside_at(c.tree, x, z, 4.0);
    ASSERT_TRUE(y);
    EXPECT_GT(*y, 0.15) << a.group;
  }
}

TEST(Dermasterias, EveryArmDrawsItsOwnShape) {
  const std::string spec =
      "scene:\n  - kind: dermasterias_imbricata\n    arms: {length: {min: 8, max: 12}, base_radius: {min: 2, max: 2.6}, "
      "tip_radius: {min: 0.6, max: 0.9}, tip_lift: {min: 10, max: 40}, bend: {min: -15, max: 15}}\n";
  const CompiledSpec c = compile_text("version: 1\nseed: 5\n" + spec);
  std::set<double> lengths, rates, bends, bases, tips;
  for (const Feature& a : of_kind(c, "arm")) lengths.insert(a.length);
  for (NodeId i = 0; i < c.tree.size(); ++i) {
    const Node& n = c.tree.node(i);
    if (n.origin.find("/skin") != std::string::npos) continue;
    if (const auto* b = std::get_if<Bend>(&n.data)) (n.origin.ends_with("/tip_lift") ? rates : bends).insert(b->rate);
    if (const auto* k = std::get_if<Cone>(&n.data); k && n.origin.find("/arms/arm/") != std::string::npos) {
      bases.insert(k->radius_a);
      tips.insert(k->radius_b);
    }
  }
  EXPECT_EQ(lengths.size(), 5u);
  EXPECT_EQ(rates.size(), 5u);
  EXPECT_EQ(bends.size(), 5u);
  EXPECT_EQ(bases.size(), 5u);
  EXPECT_EQ(tips.size(), 5u);
  for (double l : lengths) EXPECT_TRUE(l >= 8 && l <= 12) << l;
  // The same seed gives the same bytes, another seed another star.
  EXPECT_EQ(dump_tree(c), dump_tree(compile_text("version: 1\nseed: 5\n" + spec)));
  EXPECT_NE(dump_tree(c), dump_tree(compile_text("version: 1\nseed: 6\n" + spec)));
  // A plain number is every arm's.
  std::set<double> fixed;
  for (const Feature& a : of_kind(compile_text("version: 1\nscene:\n  - kind: dermasterias_imbricata\n    arms: {length: 9}\n"), "arm"))
    fixed.insert(a.length);
  EXPECT_EQ(fixed.size(), 1u);
}

TEST(Dermasterias, BumpsStandOutAndShowTheirColour) {
  // Every visible bump (pushed in less than half its radius) rises at least 0.35 of its
  // radius over the skin around it, and its own field is at least 80% of the winning
  // group's at its top: that is its share of the colour there.
  for (const char* example : {"dermasterias_imbricata.yaml", "dermasterias_imbricata_smooth.yaml"}) {
    const CompiledSpec c = load_example(example);
    double least_share = 1, least_relief = 1e9;
    int visible = 0;
    for (const Feature& b : of_kind(c, "bump")) {
      if (b.depth >= 0.5 * b.radius) continue;
      ++visible;
      const BumpLook look = look_of(c, b);
      EXPECT_GE(look.share, 0.8) << example << " bump at " << b.position.x << ", " << b.position.y << ", " << b.position.z;
      EXPECT_GE(look.relief, 0.35 * b.radius) << example << " bump at " << b.position.x << ", " << b.position.y << ", " << b.position.z;
      least_share = std::min(least_share, look.share);
      least_relief = std::min(least_relief, look.relief / b.radius);
    }
    EXPECT_GT(visible, 10) << example;
    RecordProperty(std::string(example) + "_least_share", std::to_string(least_share));
    RecordProperty(std::string(example) + "_least_relief_over_radius", std::to_string(least_relief));
  }
}

TEST(Dermasterias, TheMadreporiteIsALightButtonOffCentre) {
  // In the default star and among the smooth star's centre bumps, which keep clear of it.
  for (const CompiledSpec& c : {compile_text("version: 1\nscene:\n  - kind: dermasterias_imbricata\n"),
                                load_example("dermasterias_imbricata_smooth.yaml")}) {
  const auto m = of_kind(c, "madreporite");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_GT(std::hypot(m[0].position.x, m[0].position.z), 1.2);
  EXPECT_GT(m[0].direction.y, 0.8);
  const vec3 apex = crossing(c.tree, c.tree.root(), m[0].position, m[0].direction, 0.002, 3.0);
  EXPECT_GT(glm::dot(apex - m[0].position, m[0].direction), 0.6 * m[0].radius);
  const Colour at = colour_at(c.tree, apex), want = *colour_from_hex("#eadcb8");
  EXPECT_NEAR(at.r, want.r, 0.05);
  EXPECT_NEAR(at.g, want.g, 0.05);
  EXPECT_NEAR(at.b, want.b, 0.05);
  }
  // radius 0 leaves it out
  EXPECT_TRUE(of_kind(compile_text("version: 1\nscene:\n  - kind: dermasterias_imbricata\n    disk: {madreporite: {radius: 0}}\n"),
                      "madreporite").empty());
}

TEST(Dermasterias, DefaultsComeFromTheSchema) {
  // The star has no defaults of its own: what it builds with no keys given is what the
  // schema's defaults say.
  std::ifstream in(test::source_dir() + "/schema/reef.schema.json");
  const nlohmann::json schema = nlohmann::json::parse(in);
  const auto& props = schema["definitions"]["dermasterias_imbricata"]["properties"];
  auto colour_default = [&](const char* key) { return *colour_from_hex(props["colours"]["properties"][key]["default"].get<std::string>()); };
  const CompiledSpec c = compile_text("version: 1\nscene:\n  - kind: dermasterias_imbricata\n");
  const Node& disk = c.tree.node(find_origin(c.tree, "/scene/0/disk"));
  ASSERT_TRUE(disk.pattern);
  const auto& mottle = std::get<Mottle>(*disk.pattern);
  EXPECT_EQ(colour_to_hex(mottle.base), colour_to_hex(colour_default("skin")));
  EXPECT_EQ(colour_to_hex(mottle.blotch), colour_to_hex(colour_default("blotch")));
  EXPECT_EQ(colour_to_hex(mottle.outline), colour_to_hex(colour_default("outline")));
  EXPECT_EQ(colour_to_hex(*c.tree.node(find_origin(c.tree, "/scene/0/substrate")).colour), colour_to_hex(colour_default("oral")));
  EXPECT_EQ(colour_to_hex(*c.tree.node(find_origin(c.tree, "/scene/0/disk/madreporite")).colour),
            colour_to_hex(colour_default("madreporite")));
  EXPECT_DOUBLE_EQ(std::get<Cone>(disk.data).radius_a, props["disk"]["properties"]["radius"]["default"].get<double>());
  EXPECT_EQ(of_kind(c, "arm").size(), props["arms"]["properties"]["count"]["default"].get<std::size_t>());
  const auto& length = props["arms"]["properties"]["length"]["default"];
  for (const Feature& a : of_kind(c, "arm")) EXPECT_DOUBLE_EQ(a.length, length.get<double>());
}

}  // namespace
}  // namespace reef::compiler
