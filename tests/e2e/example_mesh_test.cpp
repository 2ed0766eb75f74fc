// Checks a written .glb on its own terms, independently of the mesher that made it:
// every edge once in each direction, one closed outward piece per node, unit normals,
// colours present.
#include <gtest/gtest.h>

#include "reef/export/gltf.hpp"
#include "support/helpers.hpp"

namespace reef {
namespace {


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
    // Metres: a creature is centimetres across, not metres.
    EXPECT_LT(nm.mesh.bounds().diagonal(), 2.0);
    EXPECT_GT(nm.mesh.bounds().diagonal(), 0.005);
  }
}

}  // namespace
}  // namespace reef
