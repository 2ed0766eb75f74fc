// Raw scene items of several pieces compile; a declared count that the mesh misses fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "reef/export/gltf.hpp"
#include "support/helpers.hpp"
#include "support/run_reefc.hpp"

namespace reef {
namespace {

namespace fs = std::filesystem;

struct PiecesCli : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("reef_pieces_cli_" + std::to_string(::getpid()));
  fs::path glb = dir / "out.glb";
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  // `count` spheres far apart in one union, with the given pieces line (or none).
  fs::path spec(std::size_t count, const std::string& pieces) {
    const fs::path p = dir / ("spheres_" + std::to_string(count) + ".yaml");
    std::ofstream out(p);
    out << "version: 1\nmesh: {quality: draft}\nscene:\n  - kind: union\n    name: spheres\n" << pieces << "    children:\n";
    for (std::size_t i = 0; i < count; ++i) out << "      - {kind: point, radius: 1, centre: [" << 6 * i << ", 0, 0]}\n";
    return p;
  }
  test::ReefcRun compile(const fs::path& s) { return test::run_reefc("compile " + s.string() + " -o " + glb.string() + " --quiet"); }
};

TEST_F(PiecesCli, ARawItemOfSeveralPiecesCompiles) {
  const test::ReefcRun r = compile(spec(2, ""));
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<NamedMesh> meshes;
  ASSERT_TRUE(read_gltf(glb.string(), meshes).ok());
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_TRUE(test::is_closed_manifold(meshes[0].mesh, 2));  // really two pieces, each closed
  fs::remove(glb);
  EXPECT_EQ(compile(spec(3, "    pieces: 3\n")).code, 0);
  EXPECT_EQ(compile(spec(3, "    pieces: any\n")).code, 0);
}

TEST_F(PiecesCli, ADeclaredCountTheMeshMissesFailsAndWritesNothing) {
  const test::ReefcRun r = compile(spec(3, "    pieces: 2\n"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("scene item 'spheres': the mesh has 3 separate pieces where 2 were expected: parts of the "
                       "model do not touch (/scene/0/pieces says 2; pieces: any accepts any number)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(glb));
  const test::ReefcRun one = compile(spec(1, "    pieces: 2\n"));
  EXPECT_EQ(one.code, 1);
  EXPECT_NE(one.err.find("the mesh has 1 piece where 2 were expected"), std::string::npos) << one.err;
  EXPECT_FALSE(fs::exists(glb));
}

}  // namespace
}  // namespace reef
