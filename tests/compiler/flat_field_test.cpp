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

}  // namespace
}  // namespace reef
