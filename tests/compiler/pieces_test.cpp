// How many separate pieces a scene item may mesh to: the check, and what the spec says.
#include <gtest/gtest.h>

#include "reef/compiler/compile.hpp"
#include "reef/mesh/mesh_tree.hpp"

namespace reef::compiler {
namespace {

TEST(Pieces, TheCheckNamesBothCountsAndWhatTheyMean) {
  EXPECT_TRUE(check_pieces(1, 1).ok());
  EXPECT_TRUE(check_pieces(3, 3).ok());
  EXPECT_TRUE(check_pieces(7, 0).ok());  // 0: any number
  const Status apart = check_pieces(2, 1);
  EXPECT_EQ(apart.code, StatusCode::mesh_components);
  EXPECT_EQ(apart.message, "the mesh has 2 separate pieces where 1 was expected: parts of the model do not touch");
  EXPECT_EQ(check_pieces(3, 2).message, "the mesh has 3 separate pieces where 2 were expected: parts of the model do not touch");
  EXPECT_EQ(check_pieces(1, 2).message,
            "the mesh has 1 piece where 2 were expected: parts of the model meant to stay apart touch");
}

LoadedSpec load(const std::string& scene) { return load_spec_text("version: 1\nscene:\n" + scene, "spec.yaml"); }

std::string first_error(const LoadedSpec& s) {
  for (const Diagnostic& d : s.diagnostics.list())
    if (d.severity == Severity::error) return d.pointer + ": " + d.message;
  return "";
}

TEST(Pieces, ARawItemAcceptsAnyNumberUnlessItSaysHowMany) {
  const std::string two = "    children:\n      - {kind: point, radius: 1}\n      - {kind: point, radius: 1, centre: [9, 0, 0]}\n";
  const LoadedSpec any = load("  - kind: union\n" + two);
  ASSERT_TRUE(any.spec) << first_error(any);
  EXPECT_EQ(any.spec->items[0].pieces, 0u);
  EXPECT_FALSE(any.spec->items[0].creature);
  const LoadedSpec said_any = load("  - kind: union\n    pieces: any\n" + two);
  ASSERT_TRUE(said_any.spec) << first_error(said_any);
  EXPECT_EQ(said_any.spec->items[0].pieces, 0u);
  const LoadedSpec said_two = load("  - kind: union\n    pieces: 2\n" + two);
  ASSERT_TRUE(said_two.spec) << first_error(said_two);
  EXPECT_EQ(said_two.spec->items[0].pieces, 2u);

  EXPECT_EQ(first_error(load("  - kind: union\n    pieces: 0\n" + two)), "/scene/0/pieces: found 0, expected at least 1");
  EXPECT_FALSE(load("  - kind: union\n    pieces: some\n" + two).spec);
  EXPECT_FALSE(load("  - kind: union\n    pieces: 1.5\n" + two).spec);
}

TEST(Pieces, ANestedNodeHasNoPiecesOfItsOwn) {
  const LoadedSpec nested = load("  - kind: union\n    children:\n      - {kind: point, radius: 1, pieces: 1}\n");
  EXPECT_FALSE(nested.spec);
  EXPECT_NE(first_error(nested).find("/scene/0/children/0/pieces: 'pieces' belongs on a scene item"), std::string::npos)
      << first_error(nested);
}

TEST(Pieces, ACreatureIsOnePiece) {
  const LoadedSpec star = load("  - kind: dermasterias_imbricata\n");
  ASSERT_TRUE(star.spec) << first_error(star);
  EXPECT_EQ(star.spec->items[0].pieces, 1u);
  EXPECT_TRUE(star.spec->items[0].creature);
  EXPECT_TRUE(load("  - kind: stomphia_coccinea\n    pieces: 1\n").spec);  // saying so is allowed
  const LoadedSpec two = load("  - kind: stomphia_coccinea\n    pieces: 2\n");
  EXPECT_FALSE(two.spec);
  EXPECT_EQ(first_error(two), "/scene/0/pieces: found 2, expected 1");
  EXPECT_FALSE(load("  - kind: stomphia_coccinea\n    pieces: any\n").spec);

  // A creature that falls apart is an error that says it is a creature.
  const Status apart = check_item_pieces(star.spec->items[0], 2);
  EXPECT_EQ(apart.code, StatusCode::mesh_components);
  EXPECT_EQ(apart.message,
            "the mesh has 2 separate pieces where 1 was expected: parts of the model do not touch "
            "(a dermasterias_imbricata is always one piece)");
  EXPECT_TRUE(check_item_pieces(star.spec->items[0], 1).ok());
}

TEST(Pieces, MeshingACreatureThatFallsApartFails) {
  // No creature falls apart cheaply: two spheres apart, lowered as a raw item, then marked
  // as the creature the generator would have made, go through the same meshing path.
  LoadedSpec s = load("  - kind: union\n    name: anemone\n    children:\n      - {kind: point, radius: 1}\n"
                      "      - {kind: point, radius: 1, centre: [6, 0, 0]}\n");
  ASSERT_TRUE(s.spec) << first_error(s);
  SceneItem& item = s.spec->items[0];
  item.kind = "stomphia_coccinea";
  item.creature = true;
  item.pieces = 1;
  CompileOptions options;
  options.quality = QualityPreset::draft;
  options.threads = 1;
  const std::vector<ItemMesh> meshes = mesh_spec(*s.spec, options);
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].result.status.code, StatusCode::mesh_components);
  EXPECT_EQ(meshes[0].result.status.message,
            "the mesh has 2 separate pieces where 1 was expected: parts of the model do not touch "
            "(a stomphia_coccinea is always one piece)");
  // The same item as what it really is, a raw item that said nothing: any number.
  item.creature = false;
  item.pieces = 0;
  EXPECT_TRUE(mesh_spec(*s.spec, options)[0].result.status.ok());
}

TEST(Pieces, ARawItemsErrorPointsAtItsKey) {
  const LoadedSpec s = load("  - kind: union\n    pieces: 2\n    children:\n      - {kind: point, radius: 1}\n");
  ASSERT_TRUE(s.spec) << first_error(s);
  EXPECT_TRUE(check_item_pieces(s.spec->items[0], 2).ok());
  EXPECT_EQ(check_item_pieces(s.spec->items[0], 3).message,
            "the mesh has 3 separate pieces where 2 were expected: parts of the model do not touch "
            "(/scene/0/pieces says 2; pieces: any accepts any number)");
}

}  // namespace
}  // namespace reef::compiler
