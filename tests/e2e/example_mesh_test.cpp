// Checks a written .glb on its own terms, independently of the mesher that made it:
// every edge once in each direction, one closed outward piece per node, unit normals,
// colours present.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "reef/export/gltf.hpp"
#include "support/helpers.hpp"

namespace reef {
namespace {

// Each example's items across their bounding boxes, in metres: measured at draft
// (`reefc compile examples/NAME.yaml --quality draft`, the diagonal of each mesh's box),
// allowed 15% either way for the other presets, so that a unit error of 10x fails. A
// timeline's item spans the range of its frames (the escape response's anemone contracts
// and stretches). A new example needs its line here.
struct ExpectedSize {
  const char* example;
  const char* item;
  double lo, hi;  // measured at draft, metres
};
constexpr ExpectedSize kSizes[] = {
    {"dermasterias_imbricata", "dermasterias_imbricata", 0.2837, 0.2837},
    {"dermasterias_imbricata_smooth", "dermasterias_imbricata_smooth", 0.3016, 0.3016},
    {"sea_urchin", "sea_urchin", 0.1261, 0.1261},
    {"stomphia_coccinea_64", "stomphia_coccinea_64", 0.0870, 0.0870},
    {"stomphia_coccinea_72", "stomphia_coccinea", 0.0870, 0.0870},
    {"stomphia_coccinea_bent", "stomphia_coccinea_bent", 0.1402, 0.1402},
    {"urticina_crassicornis", "urticina_crassicornis", 0.1174, 0.1174},
    {"tide_pool", "stomphia_coccinea", 0.0872, 0.0872},
    {"tide_pool", "dermasterias_imbricata", 0.2779, 0.2779},
    {"escape_response", "stomphia_coccinea", 0.0744, 0.1074},
    {"escape_response", "dermasterias_imbricata", 0.2769, 0.2769},
    {"escape_response", "rock", 0.4520, 0.4520},  // 16 cm in radius: 0.3956 at 14 cm, scaled
    // A bed's instances by species (bed/SPECIES/INDEX), from the smallest to the largest.
    {"reef_bed", "rock", 1.592, 1.592},
    {"reef_bed", "bed/dermasterias_imbricata", 0.1037, 0.1278},
    {"reef_bed", "bed/sea_urchin", 0.0461, 0.0648},
    {"reef_bed", "bed/stomphia_coccinea", 0.0344, 0.0553},
};

const ExpectedSize* expected_size(const std::string& example, const std::string& item) {
  for (const ExpectedSize& e : kSizes)
    if (example == e.example && item == e.item) return &e;
  return nullptr;
}


TEST(ExampleMesh, IsAClosedOrientedManifoldPerNode) {
  const char* path = std::getenv("REEF_GLB");
  ASSERT_NE(path, nullptr) << "set REEF_GLB to the file to check";
  std::vector<NamedMesh> meshes;
  const Status s = read_gltf(path, meshes);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_FALSE(meshes.empty());
  for (const NamedMesh& nm : meshes) {
    SCOPED_TRACE(nm.name);
    EXPECT_FALSE(nm.name.empty());
    EXPECT_GT(nm.mesh.triangles.size(), 100u);
    EXPECT_TRUE(test::is_closed_manifold(nm.mesh));
    ASSERT_EQ(nm.mesh.normals.size(), nm.mesh.positions.size());
    for (const vec3& n : nm.mesh.normals) ASSERT_NEAR(glm::length(n), 1.0, 1e-5);
    ASSERT_EQ(nm.mesh.colours.size(), nm.mesh.positions.size());
    // Metres: each item its own size (a flipbook's meshes are named ITEM_mesh_K).
    const std::string example = std::filesystem::path(path).filename().string().substr(
        0, std::filesystem::path(path).filename().string().find('.'));
    const std::string item =
        std::regex_replace(std::regex_replace(nm.name, std::regex("_mesh(_[0-9]+)?$"), ""), std::regex("/[0-9]+$"), "");
    const ExpectedSize* want = expected_size(example, item);
    ASSERT_NE(want, nullptr) << "no expected size for " << example << " / " << item << ": add it to kSizes";
    const double size = nm.mesh.bounds().diagonal();
    EXPECT_GT(size, 0.85 * want->lo) << example << " / " << item;
    EXPECT_LT(size, 1.15 * want->hi) << example << " / " << item;
  }
}

}  // namespace
}  // namespace reef
