// The lowering's features live on the nodes that make them and are collected from the
// tree: the warps and transforms over a node move its features as they move the node.
#include <gtest/gtest.h>

#include <map>

#include "reef/compiler/compile.hpp"
#include "reef/eval/evaluate.hpp"
#include "support/helpers.hpp"
#include "support/spec_helpers.hpp"

namespace reef::compiler {
namespace {

using test::compile_text;
using test::load_example;
using test::of_kind;

// A column of five points, as a scene item or as the child of one (indented by `in`).
std::string grid(const std::string& in) {
  return in + "kind: grid\n" + in + "counts: [1, 5, 1]\n" + in + "spacing: [1, 1, 1]\n" + in + "centre: [0, 2, 0]\n" + in +
         "child: {kind: point, centre: [0, 0, 0], radius: 0.3}\n";
}

// Pattern copies under a raw bend under a transform: each copy's feature is where the
// bend and the transform took its point, the centre of a sphere of the tree (F = 1 there,
// the kernel's top), not where the grid put it.
TEST(Features, PatternCopiesUnderABendAndATransformLandOnTheirPoints) {
  const CompiledSpec flat = compile_text("version: 1\nscene:\n  - name: bent\n" + grid("    "));
  const CompiledSpec bent = compile_text(
      "version: 1\nscene:\n  - kind: bend\n    name: bent\n    angle: 90\n    range: [0, 4]\n"
      "    transform: {translate: [1, 2, 3], rotate: [0, 30, 20], scale: 1.2}\n    child:\n" + grid("      "));
  const auto before = of_kind(flat, "pattern_copy"), after = of_kind(bent, "pattern_copy");
  ASSERT_EQ(before.size(), 5u);
  ASSERT_EQ(after.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(after[k].item, "bent");
    EXPECT_NEAR(evaluate(bent.tree, after[k].position).value, 1.0, 1e-9) << k;
    EXPECT_NEAR(evaluate(flat.tree, before[k].position).value, 1.0, 1e-9) << k;
    EXPECT_LT(evaluate(bent.tree, before[k].position).value, 0.5) << k;  // the unmoved place is off the shape
    EXPECT_GT(glm::length(after[k].position - before[k].position), 1.0) << k;
  }
}

// The global bend (a turn aside and a curl over the top) carries the crown: every
// tentacle's tip is inside its bent tentacle, where the unbent tip is not.
TEST(Features, TheBentAnemonesTipsFollowTheBend) {
  const CompiledSpec bent = load_example("stomphia_coccinea_bent.yaml");
  const CompiledSpec upright = compile_text(
      "version: 1\nseed: 13\nscene:\n  - kind: stomphia_coccinea\n    name: stomphia_coccinea_bent\n"
      "    transform: {rotate: [0, 45, 0]}\n    body: {height: 16}\n");
  const auto tips = of_kind(bent, "tentacle_tip"), unbent = of_kind(upright, "tentacle_tip");
  ASSERT_EQ(tips.size(), 72u);
  ASSERT_EQ(unbent.size(), 72u);
  std::size_t off = 0;
  for (std::size_t k = 0; k < tips.size(); ++k) {
    EXPECT_GT(evaluate(bent.tree, tips[k].position).value, kIso) << k;
    EXPECT_GT(evaluate(upright.tree, unbent[k].position).value, kIso) << k;
    off += evaluate(bent.tree, unbent[k].position).value < kIso;
  }
  EXPECT_EQ(off, 72u);
  EXPECT_EQ(of_kind(bent, "mouth").size(), 1u);
  EXPECT_EQ(of_kind(bent, "tentacle_base").size(), 72u);
}

// A transform on a creature moves all its features rigidly with it.
TEST(Features, ACreaturesTransformMovesItsFeatures) {
  const std::string star = "version: 1\nscene:\n  - kind: dermasterias_imbricata\n    name: star\n    arms: {bend: 20}\n";
  const CompiledSpec still = compile_text(star);
  const CompiledSpec moved = compile_text(star + "    transform: {translate: [4, 1, -2], rotate: [0, 50, 0]}\n");
  const Affine a = Affine::compose({4, 1, -2}, {0, 50, 0}, vec3(1));
  ASSERT_EQ(still.features.size(), moved.features.size());
  ASSERT_GT(of_kind(moved, "bump").size(), 100u);
  ASSERT_EQ(of_kind(moved, "arm").size(), 5u);
  for (std::size_t i = 0; i < moved.features.size(); ++i) {
    const Feature &f = moved.features[i], &g = still.features[i];
    EXPECT_EQ(f.kind, g.kind);
    EXPECT_NEAR(glm::length(f.position - to_world(a, g.position)), 0.0, 1e-9) << i;
    EXPECT_NEAR(glm::length(f.direction - mat3(a.forward) * g.direction), 0.0, 1e-9) << i;
    EXPECT_GT(glm::length(f.position - g.position), 1.0) << i;
  }
}

// Each item's features are its own, once, also when a contact puts its partner under it.
TEST(Features, ItemsInContactKeepTheirOwnFeatures) {
  const CompiledSpec pool = load_example("tide_pool.yaml");
  ASSERT_EQ(pool.items.size(), 2u);
  std::map<std::string, std::map<std::string, int>> counts;
  for (const Feature& f : pool.features) ++counts[f.item][f.kind];
  for (const SceneItem& item : pool.items) {
    const bool anemone = item.kind == "stomphia_coccinea";
    EXPECT_EQ(counts[item.name]["tentacle_tip"], anemone ? 72 : 0) << item.name;
    EXPECT_EQ(counts[item.name]["arm"], anemone ? 0 : 5) << item.name;
    EXPECT_EQ(counts[item.name]["mouth"], anemone ? 1 : 0) << item.name;
  }
}

// Every frame of a timeline has its own tree and its own features: the anemone's tips are
// inside its tentacles in every frame, as each frame's column bends and contracts.
TEST(Features, TimelineFramesCarryTheirOwnFeatures) {
  const LoadedSpec s = load_spec(test::source_dir() + "/examples/escape_response.yaml");
  ASSERT_TRUE(s.frames);
  const std::vector<CompiledSpec>& frames = *s.frames;
  ASSERT_GT(frames.size(), 4u);
  const auto first = of_kind(frames[0], "tentacle_tip");
  ASSERT_EQ(first.size(), 72u);
  std::size_t moved = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].features.size(), frames[0].features.size()) << k;
    const auto tips = of_kind(frames[k], "tentacle_tip");
    ASSERT_EQ(tips.size(), 72u);
    double far = 0;
    for (std::size_t i = 0; i < tips.size(); ++i) {
      EXPECT_GT(evaluate(frames[k].tree, tips[i].position).value, kIso) << k << " " << i;
      far = std::max(far, glm::length(tips[i].position - first[i].position));
    }
    moved += far > 1.0;
  }
  EXPECT_GT(moved, 5u);
}

}  // namespace
}  // namespace reef::compiler
