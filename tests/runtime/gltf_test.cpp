#include "reef/export/gltf.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "reef/mesh/mesh_tree.hpp"
#include "support/helpers.hpp"

namespace reef {
namespace {

Mesh sphere_mesh(double radius, QualityPreset q = QualityPreset::draft) {
  Tree t;
  Node n;
  n.data = Point{{0, 0, 0}, {Kernel::wyvill, radius}};
  n.colour = Colour{0.9, 0.5, 0.2};
  t.set_root(t.add(n));
  t.finalise();
  MeshOptions o;
  o.quality = quality_for(q);
  MeshResult r = mesh_tree(t, t.root(), o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.mesh;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("reef_gltf_test_" + name)).string();
}

TEST(Gltf, GlbRoundTripsPositionsInMetresWithColours) {
  const Mesh m = sphere_mesh(2.0);
  GltfOptions opt;
  opt.metres_per_unit = 0.01;
  const std::string path = temp_path("a.glb");
  ASSERT_TRUE(write_gltf({{"blob", m}}, opt, path).ok());
  std::vector<NamedMesh> back;
  ASSERT_TRUE(read_gltf(path, back).ok());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].name, "blob");
  ASSERT_EQ(back[0].mesh.positions.size(), m.positions.size());
  EXPECT_EQ(back[0].mesh.triangles, m.triangles);
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    ASSERT_NEAR(glm::length(back[0].mesh.positions[i] - m.positions[i] * 0.01), 0.0, 1e-7);
  ASSERT_EQ(back[0].mesh.colours.size(), m.positions.size());
  EXPECT_NEAR(back[0].mesh.colours[0].r, 0.9, 0.01);
  EXPECT_NEAR(back[0].mesh.colours[0].g, 0.5, 0.01);
  EXPECT_TRUE(test::is_closed_manifold(back[0].mesh));
}

TEST(Gltf, BytesAreDeterministicAndGlbIsWellFormed) {
  const Mesh m = sphere_mesh(1.0);
  GltfOptions opt;
  opt.extras = {{"seed", "1"}};
  const GltfBytes a = encode_gltf({{"x", m}}, opt, true), b = encode_gltf({{"x", m}}, opt, true);
  EXPECT_EQ(a.main, b.main);
  ASSERT_GE(a.main.size(), 20u);
  EXPECT_EQ(std::memcmp(a.main.data(), "glTF", 4), 0);
  std::uint32_t total = 0, json_len = 0;
  std::memcpy(&total, a.main.data() + 8, 4);
  std::memcpy(&json_len, a.main.data() + 12, 4);
  EXPECT_EQ(total, a.main.size());
  EXPECT_EQ(json_len % 4, 0u);
  const std::string json(a.main.begin() + 20, a.main.begin() + 20 + json_len);
  EXPECT_NE(json.find("\"generator\":\"Reef\""), std::string::npos);
  EXPECT_NE(json.find("\"COLOR_0\""), std::string::npos);
  EXPECT_NE(json.find("\"componentType\":5123"), std::string::npos);  // 16-bit indices for a small mesh
}

TEST(Gltf, LargeMeshesUse32BitIndices) {
  Mesh m;
  for (std::uint32_t i = 0; i < 70000; ++i) m.positions.push_back({double(i), 0, 0});
  m.triangles.push_back({0, 1, 69999});
  const GltfBytes a = encode_gltf({{"x", m}}, GltfOptions{}, true);
  std::uint32_t json_len = 0;
  std::memcpy(&json_len, a.main.data() + 12, 4);
  const std::string json(a.main.begin() + 20, a.main.begin() + 20 + json_len);
  EXPECT_NE(json.find("\"componentType\":5125"), std::string::npos);
}

TEST(Gltf, TextGltfWritesItsBufferBeside) {
  const Mesh m = sphere_mesh(1.0);
  const std::string path = temp_path("b.gltf");
  ASSERT_TRUE(write_gltf({{"blob", m}}, GltfOptions{}, path).ok());
  EXPECT_TRUE(std::filesystem::exists(temp_path("b.bin")));
  std::vector<NamedMesh> back;
  ASSERT_TRUE(read_gltf(path, back).ok());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].mesh.triangles, m.triangles);
}

TEST(Gltf, ReadingAMissingFileIsAnError) {
  std::vector<NamedMesh> back;
  EXPECT_EQ(read_gltf(temp_path("missing.glb"), back).code, StatusCode::io_error);
}

}  // namespace
}  // namespace reef
