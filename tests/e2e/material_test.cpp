// Per-part materials end to end: the anemone's tentacles and disk translucent, its column
// opaque, written as one glTF primitive per material over one vertex array, and read back
// as one closed surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <unistd.h>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/eval/evaluate.hpp"
#include "reef/render/render.hpp"
#include "support/helpers.hpp"

namespace reef::compiler {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Triangle = std::array<std::uint32_t, 3>;

CompiledSpec spec_from(const std::string& text) {
  LoadedSpec s = load_spec_text(text, "inline.yaml");
  for (const auto& d : s.diagnostics.list()) ADD_FAILURE() << format_diagnostic(d, DiagnosticFormat::text);
  EXPECT_TRUE(s.spec);
  return std::move(*s.spec);
}

// A written file, taken apart by hand (not by read_gltf): its JSON and its binary chunk.
struct Glb {
  json doc;
  std::vector<unsigned char> bin;
  // The triangles of one primitive, from its own index accessor.
  std::vector<Triangle> triangles(const json& prim) const {
    const json& acc = doc["accessors"][prim["indices"].get<int>()];
    const json& view = doc["bufferViews"][acc["bufferView"].get<int>()];
    const std::size_t offset = view.value("byteOffset", 0) + acc.value("byteOffset", 0);
    const std::size_t count = acc["count"];
    std::vector<Triangle> out;
    for (std::size_t i = 0; i + 2 < count; i += 3) {
      Triangle t{};
      for (std::size_t k = 0; k < 3; ++k) {
        if (acc["componentType"] == 5123) {
          std::uint16_t v;
          std::memcpy(&v, bin.data() + offset + 2 * (i + k), 2);
          t[k] = v;
        } else {
          std::memcpy(&t[k], bin.data() + offset + 4 * (i + k), 4);
        }
      }
      out.push_back(t);
    }
    return out;
  }
};

Glb parse_glb(const std::vector<unsigned char>& bytes) {
  Glb g;
  std::uint32_t json_len = 0, bin_len = 0;
  std::memcpy(&json_len, bytes.data() + 12, 4);
  g.doc = json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_len);
  const std::size_t bin_at = 20 + json_len;
  if (bin_at + 8 <= bytes.size()) {
    std::memcpy(&bin_len, bytes.data() + bin_at, 4);
    g.bin.assign(bytes.begin() + bin_at + 8, bytes.begin() + bin_at + 8 + bin_len);
  }
  return g;
}

// The same triangle whichever corner it is written from.
Triangle canonical(Triangle t) {
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

// The 72 anemone at its preview quality, compiled once for the whole suite.
class AnemoneMaterials : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    LoadedSpec s = load_spec(test::source_dir() + "/examples/stomphia_coccinea_72.yaml");
    ASSERT_TRUE(s.spec);
    spec_ = new CompiledSpec(std::move(*s.spec));
    std::vector<ItemMesh> meshes = mesh_spec(*spec_, CompileOptions{});
    ASSERT_EQ(meshes.size(), 1u);
    ASSERT_TRUE(meshes[0].result.status.ok()) << meshes[0].result.status.message;
    mesh_ = new Mesh(meshes[0].result.mesh);
    // Per process: ctest runs each test in a process of its own, some side by side.
    path_ = new std::string(
        (fs::temp_directory_path() / ("reef_material_test_72." + std::to_string(::getpid()) + ".glb")).string());
    const GltfOptions options = gltf_options_for(*spec_, s.hash, spec_->preset);
    ASSERT_TRUE(write_gltf({{meshes[0].name, *mesh_}}, options, *path_).ok());
    glb_ = new Glb(parse_glb(encode_gltf({{meshes[0].name, *mesh_}}, options, true).main));
  }
  static void TearDownTestSuite() {
    if (path_) fs::remove(*path_);
    delete spec_;
    delete mesh_;
    delete glb_;
    delete path_;
  }
  static const json& doc() { return glb_->doc; }
  static std::string material_name(std::uint32_t part, const Mesh& m) {
    const auto& p = m.parts.at(part);
    return p ? p->name : "";
  }

  static CompiledSpec* spec_;
  static Mesh* mesh_;
  static Glb* glb_;
  static std::string* path_;
};
CompiledSpec* AnemoneMaterials::spec_ = nullptr;
Mesh* AnemoneMaterials::mesh_ = nullptr;
Glb* AnemoneMaterials::glb_ = nullptr;
std::string* AnemoneMaterials::path_ = nullptr;

TEST_F(AnemoneMaterials, EveryTriangleBelongsToExactlyOnePrimitiveAndTheMergedMeshIsClosed) {
  ASSERT_EQ(doc()["meshes"].size(), 1u);
  const json& prims = doc()["meshes"][0]["primitives"];
  ASSERT_GE(prims.size(), 2u);
  // One vertex array: every primitive points at the same attribute accessors.
  std::set<int> materials;
  std::map<Triangle, int> seen;
  for (const json& prim : prims) {
    EXPECT_EQ(prim["attributes"], prims[0]["attributes"]);
    EXPECT_TRUE(materials.insert(prim["material"].get<int>()).second) << "two primitives share a material";
    for (const Triangle& t : glb_->triangles(prim)) ++seen[canonical(t)];
  }
  // Each of the mesh's triangles in exactly one primitive, and nothing else there.
  EXPECT_EQ(seen.size(), mesh_->triangles.size());
  for (const Triangle& t : mesh_->triangles) {
    const auto it = seen.find(canonical(t));
    ASSERT_NE(it, seen.end());
    EXPECT_EQ(it->second, 1);
  }
  std::size_t in_primitives = 0;
  for (const auto& [t, n] : seen) in_primitives += static_cast<std::size_t>(n);
  EXPECT_EQ(in_primitives, mesh_->triangles.size());

  // Read back as the viewer and `render --from` do: merged into one closed surface.
  std::vector<NamedMesh> back;
  ASSERT_TRUE(read_gltf(*path_, back).ok());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].mesh.positions.size(), mesh_->positions.size());
  EXPECT_EQ(back[0].mesh.triangles.size(), mesh_->triangles.size());
  ASSERT_EQ(back[0].mesh.triangle_parts.size(), back[0].mesh.triangles.size());
  EXPECT_EQ(back[0].mesh.parts.size(), prims.size());
  EXPECT_TRUE(test::is_closed_manifold(back[0].mesh));
}

TEST_F(AnemoneMaterials, TranslucentMaterialsUseTransmissionAndVolumeWithoutRequiringThem) {
  const json& used = doc()["extensionsUsed"];
  ASSERT_TRUE(used.is_array());
  EXPECT_NE(std::find(used.begin(), used.end(), "KHR_materials_transmission"), used.end());
  EXPECT_NE(std::find(used.begin(), used.end(), "KHR_materials_volume"), used.end());
  EXPECT_FALSE(doc().contains("extensionsRequired"));
  std::map<std::string, json> by_name;
  for (const json& m : doc()["materials"]) by_name[m["name"]] = m;
  ASSERT_TRUE(by_name.count("wet_skin"));
  ASSERT_TRUE(by_name.count("tentacle"));
  ASSERT_TRUE(by_name.count("oral_disk"));
  EXPECT_FALSE(by_name["wet_skin"].contains("extensions"));
  for (const char* name : {"tentacle", "oral_disk"}) {
    SCOPED_TRACE(name);
    const json& ext = by_name[name]["extensions"];
    EXPECT_GT(ext["KHR_materials_transmission"]["transmissionFactor"].get<double>(), 0.0);
    // Thickness in metres: a fraction of a centimetre.
    const double thickness = ext["KHR_materials_volume"]["thicknessFactor"];
    EXPECT_GT(thickness, 0.0);
    EXPECT_LT(thickness, 0.01);
  }
  // Every translucent material at the creature's own values: tentacles let 0.7 of the
  // light through, the disk 0.4; a tentacle's volume is as thick as its base is wide.
  std::set<double> base_widths;
  for (const Feature& f : spec_->features)
    if (f.kind == "tentacle_base") base_widths.insert(2 * f.radius * spec_->tree.metres_per_unit);
  std::size_t tentacle_materials = 0;
  for (const json& m : doc()["materials"]) {
    if (m["name"] == "wet_skin") continue;
    SCOPED_TRACE(m.dump());
    const double transmission = m["extensions"]["KHR_materials_transmission"]["transmissionFactor"];
    EXPECT_EQ(transmission, m["name"] == "tentacle" ? 0.7 : 0.4);
    if (m["name"] != "tentacle") continue;
    ++tentacle_materials;
    const double thickness = m["extensions"]["KHR_materials_volume"]["thicknessFactor"];
    bool a_base = false;
    for (double w : base_widths) a_base = a_base || std::abs(w - thickness) < 1e-12;
    EXPECT_TRUE(a_base) << thickness;
  }
  EXPECT_GE(tentacle_materials, 1u);
  // The base colour stays white, so a viewer without the extensions shows the vertex colours.
  for (const json& m : doc()["materials"])
    EXPECT_EQ(m["pbrMetallicRoughness"].value("baseColorFactor", json::array({1.0, 1.0, 1.0, 1.0})),
              json::array({1.0, 1.0, 1.0, 1.0}));
}

TEST_F(AnemoneMaterials, TentacleTipsAreTranslucentAndTheColumnsSideOpaque) {
  std::vector<NamedMesh> back;
  ASSERT_TRUE(read_gltf(*path_, back).ok());
  const Mesh& m = back[0].mesh;
  const double metres = spec_->tree.metres_per_unit;
  const auto nearest_triangle = [&](vec3 p) {
    std::size_t best = 0;
    double best_d = INFINITY;
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      const auto& t = m.triangles[i];
      const double d = glm::length((m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0 - p);
      if (d < best_d) best_d = d, best = i;
    }
    return best;
  };
  std::size_t tips = 0, translucent_tips = 0;
  for (const Feature& f : spec_->features) {
    if (f.kind != "tentacle_tip") continue;
    ++tips;
    const std::uint32_t part = m.triangle_parts[nearest_triangle(f.position * metres)];
    if (material_name(part, m) == "tentacle") ++translucent_tips;
    EXPECT_GT(m.parts[part]->transmission, 0.0);
  }
  EXPECT_EQ(tips, 72u);
  EXPECT_EQ(translucent_tips, tips);
  // The column is 1.1 cm in radius and 3.5 cm tall (the schema's defaults): its side at
  // mid-height, all round, is the opaque wet skin.
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * kPi * k / 12;
    const vec3 side{1.1 * std::cos(a), 1.75, 1.1 * std::sin(a)};
    const std::uint32_t part = m.triangle_parts[nearest_triangle(side * metres)];
    EXPECT_EQ(material_name(part, m), "wet_skin") << k;
    EXPECT_EQ(m.parts[part]->transmission, 0.0);
  }
}

TEST_F(AnemoneMaterials, TheDumpShowsTheTags) {
  const std::string dump = dump_tree(*spec_);
  EXPECT_NE(dump.find("\"name\": \"tentacle\""), std::string::npos);
  EXPECT_NE(dump.find("\"name\": \"oral_disk\""), std::string::npos);
}

// ctest passes node in REEF_NODE (to every test).
TEST_F(AnemoneMaterials, KhronosValidatorIsClean) {
  const char* node = std::getenv("REEF_NODE");
  if (node == nullptr || *node == '\0') GTEST_SKIP() << "set REEF_NODE to node (ctest sets it on every test)";
  const std::string cmd = std::string("'") + node + "' '" + test::source_dir() + "/tests/tools/validate_gltf.mjs' '" + *path_ + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

const char* kTwoBlobs = R"(version: 1
scene:
  - kind: sum
    name: blobs
    children:
      - {kind: point, centre: [0, 0, 0], radius: 1}
      - {kind: point, centre: [1.2, 0, 0], radius: 0.8%s}
)";

std::string two_blobs(const std::string& second) {
  char buf[512];
  std::snprintf(buf, sizeof buf, kTwoBlobs, second.c_str());
  return buf;
}

Glb compile_inline(const std::string& text, Mesh* mesh_out = nullptr) {
  const CompiledSpec spec = spec_from(text);
  CompileOptions co;
  co.quality = QualityPreset::draft;
  std::vector<ItemMesh> meshes = mesh_spec(spec, co);
  EXPECT_TRUE(meshes.at(0).result.status.ok()) << meshes.at(0).result.status.message;
  if (mesh_out) *mesh_out = meshes[0].result.mesh;
  return parse_glb(encode_gltf({{meshes[0].name, meshes[0].result.mesh}}, gltf_options_for(spec, "h", spec.preset), true).main);
}

TEST(Materials, ASpecWithoutTagsKeepsOnePrimitiveAndOneMaterial) {
  Mesh mesh;
  const Glb g = compile_inline(two_blobs(""), &mesh);
  EXPECT_TRUE(mesh.parts.empty());
  EXPECT_TRUE(mesh.triangle_parts.empty());
  ASSERT_EQ(g.doc["meshes"][0]["primitives"].size(), 1u);
  EXPECT_EQ(g.doc["meshes"][0]["primitives"][0]["material"], 0);
  ASSERT_EQ(g.doc["materials"].size(), 1u);
  EXPECT_EQ(g.doc["materials"][0]["name"], "wet_skin");
  EXPECT_FALSE(g.doc.contains("extensionsUsed"));
  EXPECT_EQ(g.triangles(g.doc["meshes"][0]["primitives"][0]), mesh.triangles);
}

TEST(Materials, ATaggedNodeFromASpecBecomesItsOwnPrimitive) {
  const std::string tag = ", material: {name: glassy, transmission: 0.8, thickness: 1.6, ior: 1.33}";
  const CompiledSpec spec = spec_from(two_blobs(tag));
  const Node& root = spec.tree.node(spec.items[0].root);
  ASSERT_EQ(root.children.size(), 2u);
  EXPECT_FALSE(spec.tree.node(root.children[0]).material);
  ASSERT_TRUE(spec.tree.node(root.children[1]).material);
  const Material& m = *spec.tree.node(root.children[1]).material;
  EXPECT_EQ(m.name, "glassy");
  EXPECT_DOUBLE_EQ(m.transmission, 0.8);
  EXPECT_DOUBLE_EQ(m.thickness, 1.6);
  EXPECT_DOUBLE_EQ(m.ior, 1.33);
  EXPECT_FALSE(m.roughness);
  // Each blob's far side belongs to its own part.
  EXPECT_EQ(material_at(spec.tree, spec.items[0].root, {-1.0, 0, 0}), nullptr);
  EXPECT_EQ(material_at(spec.tree, spec.items[0].root, {2.0, 0, 0}), &m);

  Mesh mesh;
  const Glb g = compile_inline(two_blobs(tag), &mesh);
  ASSERT_EQ(mesh.parts.size(), 2u);
  const json& prims = g.doc["meshes"][0]["primitives"];
  ASSERT_EQ(prims.size(), 2u);
  ASSERT_EQ(g.doc["materials"].size(), 2u);
  const json& glassy = g.doc["materials"][1];
  EXPECT_EQ(glassy["name"], "glassy");
  EXPECT_DOUBLE_EQ(glassy["extensions"]["KHR_materials_volume"]["thicknessFactor"].get<double>(), 0.016);  // metres
  EXPECT_DOUBLE_EQ(glassy["extensions"]["KHR_materials_ior"]["ior"].get<double>(), 1.33);
  EXPECT_EQ(g.triangles(prims[0]).size() + g.triangles(prims[1]).size(), mesh.triangles.size());
  // A tag on an outer node covers the whole subtree: one part again, now the tag's.
  const CompiledSpec whole = spec_from(two_blobs("").substr(0, two_blobs("").find("    children")) +
                                       "    material: {name: all, transmission: 0.5}\n" +
                                       two_blobs("").substr(two_blobs("").find("    children")));
  EXPECT_EQ(material_at(whole.tree, whole.items[0].root, {-1.0, 0, 0})->name, "all");
  EXPECT_EQ(material_at(whole.tree, whole.items[0].root, {2.0, 0, 0})->name, "all");
}

TEST(Materials, ATranslucentPartRendersDifferentlyFromTheSamePartOpaque) {
  Mesh mesh;
  compile_inline(two_blobs(""), &mesh);
  Mesh opaque = mesh, translucent = mesh;
  Material solid_part, glass_part;
  solid_part.name = "solid";
  glass_part.name = "glassy";
  glass_part.transmission = 0.8;
  opaque.parts = {solid_part};
  translucent.parts = {glass_part};
  opaque.triangle_parts.assign(mesh.triangles.size(), 0);
  translucent.triangle_parts = opaque.triangle_parts;
  RenderSettings rs;
  rs.width = 160;
  rs.height = 120;
  rs.view = View::front;
  const Image plain = render(std::span(&mesh, 1), rs);
  const Image solid = render(std::span(&opaque, 1), rs);
  const Image glass = render(std::span(&translucent, 1), rs);
  // An opaque tag draws as no tag at all.
  EXPECT_EQ(solid.rgb, plain.rgb);
  EXPECT_NE(glass.rgb, solid.rgb);
  // Face on, the background shows through: the glass is nearer the background there.
  const int x = 67, y = 60;  // the larger blob's centre
  const auto bg = background_at(y, rs.height);
  const auto s = solid.pixel(x, y), t = glass.pixel(x, y);
  ASSERT_NE(s, bg);
  int ds = 0, dt = 0;
  for (int k = 0; k < 3; ++k) ds += std::abs(int(s[k]) - int(bg[k])), dt += std::abs(int(t[k]) - int(bg[k]));
  EXPECT_LT(dt, ds);
  // Where nothing was drawn, the background is untouched.
  EXPECT_EQ(glass.pixel(1, 1), background_at(1, rs.height));
}

}  // namespace
}  // namespace reef::compiler
