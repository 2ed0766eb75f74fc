#include "reef/eval/flat_field.hpp"

#include <gtest/gtest.h>

#include "reef/compiler/compile.hpp"
#include "reef/eval/evaluate.hpp"
#include "support/helpers.hpp"

namespace reef {
namespace {

// Every node kind at once: the flat form must agree with the tree everywhere.
const char* kEverything = R"(version: 1
scene:
  - kind: stomphia_coccinea
  - kind: bend
    angle: 60
    range: [0, 2]
    child:
      kind: difference
      children:
        - kind: ricci_blend
          exponent: 3
          children:
            - {kind: cylinder, height: 2, radius: 0.5, rounding: 0.2}
            - {kind: disk, radius: 1, thickness: 0.3, centre: [0, 2, 0]}
        - {kind: point, radius: 0.3, centre: [0, 1, 0.5], kernel: soft_objects}
  - kind: twist
    rate: 30
    transform: {translate: [3, 0, 0]}
    child:
      kind: taper
      rate: 0.2
      child:
        kind: controlled_blend
        edges: [[0, 1], [1, 2]]
        children:
          - {kind: segment, a: [0, 0, 0], b: [0, 1, 0], radius: 0.2}
          - {kind: circle, ring_radius: 0.5, radius: 0.1, centre: [0, 1, 0]}
          - {kind: cone, a: [0, 1, 0], b: [0.5, 2, 0], radius_a: 0.2, radius_b: 0.05}
  - kind: precise_contact
    transform: {translate: [-3, 0, 0]}
    children:
      - {kind: point, radius: 0.6, centre: [-0.4, 0, 0]}
      - {kind: point, radius: 0.6, centre: [0.4, 0, 0]}
  - kind: intersection
    transform: {translate: [0, 0, 4], rotate: [10, 20, 30], scale: [1, 2, 1]}
    children:
      - {kind: point, radius: 1}
      - {kind: segment, a: [-2, 0, 0], b: [2, 0, 0], radius: 0.5}
)";

TEST(FlatField, AgreesWithTheTreeForEveryNodeKind) {
  const compiler::LoadedSpec loaded = compiler::load_spec_text(kEverything, "t.yaml");
  for (const auto& d : loaded.diagnostics.list()) ADD_FAILURE() << compiler::format_diagnostic(d, compiler::DiagnosticFormat::text);
  ASSERT_TRUE(loaded.spec);
  const Tree& tree = loaded.spec->tree;
  const FlatField flat(tree, tree.root());
  FlatFieldSettings naive_settings;
  naive_settings.cull = false;
  naive_settings.grids = false;
  const FlatField naive(tree, tree.root(), naive_settings);
  Pcg32 rng(31);
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const vec3 p = test::random_point(rng, tree.bounds());
    const FieldSample t = evaluate(tree, p);
    const FieldSample f = flat.sample(p);
    ASSERT_EQ(f.value, t.value) << i;
    ASSERT_EQ(flat.value(p), t.value);
    ASSERT_NEAR(glm::length(f.gradient - t.gradient), 0.0, 1e-12);
    // Without culling the same value, up to the order of additions.
    ASSERT_NEAR(naive.value(p), t.value, 1e-12);
    inside += t.value > kIso ? 1 : 0;
  }
  EXPECT_GT(inside, 100);
}

// The grid lists a child only in the cells it can reach, looking through its affine map:
// near the tentacles, where that skips the most, the values are those of no grid at all.
TEST(FlatField, GridSkipsOnlyCellsAChildCannotReach) {
  const compiler::LoadedSpec loaded = compiler::load_spec(std::string(REEF_SOURCE_DIR) + "/examples/stomphia_coccinea_72.yaml");
  ASSERT_TRUE(loaded.spec);
  const Tree& tree = loaded.spec->tree;
  const FlatField flat(tree, tree.root());
  FlatFieldSettings no_grid;
  no_grid.grids = false;
  const FlatField plain(tree, tree.root(), no_grid);
  Pcg32 rng(5);
  int near_surface = 0;
  for (const compiler::Feature& f : loaded.spec->features)
    for (int i = 0; i < 300; ++i) {
      const vec3 p = f.position + 4.0 * f.radius * vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
      const double v = plain.value(p);
      ASSERT_EQ(flat.value(p), v) << f.kind << " at " << p.x << " " << p.y << " " << p.z;
      ASSERT_EQ(flat.sample(p).value, v);
      near_surface += std::abs(v - kIso) < 0.25 ? 1 : 0;
    }
  EXPECT_GT(near_surface, 1000);
}

Tree tree_of(const compiler::LoadedSpec& loaded) {
  for (const auto& d : loaded.diagnostics.list()) ADD_FAILURE() << compiler::format_diagnostic(d, compiler::DiagnosticFormat::text);
  if (!loaded.spec) throw std::runtime_error("no spec");
  return loaded.spec->tree;
}

// `kind` over eight unit points 0.5 apart along x, after the first child `first`.
std::string wide(const std::string& kind, const std::string& extra, const std::string& first) {
  std::string s = "  - kind: " + kind + "\n" + extra + "    transform: {translate: [0, 0, 6]}\n    children:\n" + first;
  for (int i = 1; i < 8; ++i) s += "      - {kind: point, radius: 1, centre: [" + std::to_string(0.5 * i) + ", 0, 0]}\n";
  return s;
}

// Only the combiners whose value ignores their zero children get a grid: one that left out
// an intersection's zeros, or a difference's (whose zero subtrahend still caps a sum above
// 2T), would give those cells a wrong value.
TEST(FlatField, GridsOnlyWhereZeroChildrenChangeNothing) {
  const std::string point = "      - {kind: point, radius: 1}\n";
  const std::string twice = "      - kind: sum\n        children: [{kind: point, radius: 2}, {kind: point, radius: 2}]\n";
  const std::string spec = "version: 1\nscene:\n" + wide("sum", "", point) + wide("union", "", point) +
                           wide("ricci_blend", "    exponent: 2\n", point) + wide("intersection", "", point) +
                           wide("difference", "", twice);
  const Tree tree = tree_of(compiler::load_spec_text(spec, "t.yaml"));
  const FlatField flat(tree, tree.root());
  EXPECT_EQ(flat.grid_count(), 3u);
  Pcg32 rng(3);
  int positive = 0;
  for (int i = 0; i < 20000; ++i) {
    const vec3 p = test::random_point(rng, tree.bounds());
    const double v = evaluate(tree, p).value;
    ASSERT_EQ(flat.value(p), v) << p.x << " " << p.y << " " << p.z;
    positive += v > 0 ? 1 : 0;
  }
  EXPECT_GT(positive, 1000);
}

// Eight copies of `warp` (YAML), 3 apart along z, over two unit points 16 apart along `axis`,
// or over one segment joining them, which has the same bounds and so the same grid.
std::string warped_pair(const std::string& warp, int axis, bool joined) {
  const std::string far = axis == 0 ? "[16, 0, 0]" : "[0, 16, 0]";
  std::string s = "version: 1\nscene:\n  - kind: sum\n    children:\n";
  for (int i = 0; i < 8; ++i) {
    s += "      - " + warp + "\n        transform: {translate: [0, 0, " + std::to_string(3 * i) + "]}\n        child:\n";
    s += joined ? "          {kind: segment, a: [0, 0, 0], b: " + far + ", radius: 1}\n"
                : "          {kind: union, children: [{kind: point, radius: 1}, {kind: point, radius: 1, centre: " + far + "}]}\n";
  }
  return s;
}

// Each warp says where its rest points lie, so a grid cell between the two points, which
// the warped child's box covers, does not list it; the values stay those of the tree.
TEST(FlatField, GridLooksThroughEachWarpIntoItsChild) {
  const std::pair<std::string, int> warps[] = {
      {"kind: twist\n        rate: 20", 1}, {"kind: taper\n        rate: 0.05", 1}, {"kind: bend\n        angle: 30\n        range: [0, 2]", 0}};
  for (const auto& [warp, axis] : warps) {
    const Tree pair = tree_of(compiler::load_spec_text(warped_pair(warp, axis, false), "t.yaml"));
    const Tree joined = tree_of(compiler::load_spec_text(warped_pair(warp, axis, true), "t.yaml"));
    const FlatField flat(pair, pair.root());
    const FlatField reference(joined, joined.root());
    ASSERT_EQ(flat.grid_count(), 1u) << warp;
    ASSERT_EQ(reference.grid_count(), 1u) << warp;
    EXPECT_LT(flat.grid_entries(), reference.grid_entries() * 3 / 4) << warp;
    Pcg32 rng(11);
    for (int i = 0; i < 5000; ++i) {
      const vec3 p = test::random_point(rng, pair.bounds());
      ASSERT_EQ(flat.value(p), evaluate(pair, p).value) << warp;
    }
  }
}

}  // namespace
}  // namespace reef
