// The only translation unit that includes tinygltf.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "reef/export/gltf.hpp"
#include "reef/io/atomic_file.hpp"
#include "reef/mesh/parts.hpp"

namespace reef {

namespace {

template <typename T>
std::size_t append(std::vector<unsigned char>& buf, const std::vector<T>& data) {
  while (buf.size() % 4 != 0) buf.push_back(0);
  const std::size_t offset = buf.size();
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  buf.insert(buf.end(), bytes, bytes + data.size() * sizeof(T));
  return offset;
}

int add_view(tinygltf::Model& m, std::size_t offset, std::size_t length, int target) {
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = length;
  view.target = target;
  m.bufferViews.push_back(view);
  return static_cast<int>(m.bufferViews.size() - 1);
}

int add_accessor(tinygltf::Model& m, int view, int component, int type, std::size_t count, bool normalized = false) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = component;
  a.type = type;
  a.count = count;
  a.normalized = normalized;
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size() - 1);
}

std::uint8_t to_byte(double linear) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(linear, 0.0, 1.0) * 255.0));
}

// The vertex attributes of one mesh, written once and shared by all its primitives.
std::map<std::string, int> add_vertex_attributes(tinygltf::Model& model, std::vector<unsigned char>& buf, const Mesh& mesh,
                                                 const GltfOptions& opt) {
  const std::size_t n = mesh.positions.size();
  std::vector<float> pos(3 * n), nor(3 * n);
  std::vector<double> lo(3, INFINITY), hi(3, -INFINITY);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      const float v = static_cast<float>(mesh.positions[i][k] * opt.metres_per_unit);
      pos[3 * i + k] = v;
      lo[k] = std::min(lo[k], double(v));
      hi[k] = std::max(hi[k], double(v));
    }
    // Normalise in float so the written vector is unit to float precision.
    glm::vec3 nv = i < mesh.normals.size() ? glm::vec3(mesh.normals[i]) : glm::vec3(0, 1, 0);
    nv = glm::length(nv) > 0 ? glm::normalize(nv) : glm::vec3(0, 1, 0);
    for (int k = 0; k < 3; ++k) nor[3 * i + k] = nv[k];
  }
  std::map<std::string, int> attributes;
  const int pos_acc = add_accessor(model, add_view(model, append(buf, pos), pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  model.accessors[pos_acc].minValues = lo;
  model.accessors[pos_acc].maxValues = hi;
  attributes["POSITION"] = pos_acc;
  attributes["NORMAL"] = add_accessor(model, add_view(model, append(buf, nor), nor.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                                      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  if (mesh.colours.size() == n) {
    std::vector<std::uint8_t> col(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const Colour& c = mesh.colours[i];
      col[4 * i + 0] = to_byte(srgb_to_linear(c.r));
      col[4 * i + 1] = to_byte(srgb_to_linear(c.g));
      col[4 * i + 2] = to_byte(srgb_to_linear(c.b));
      col[4 * i + 3] = 255;
    }
    attributes["COLOR_0"] = add_accessor(model, add_view(model, append(buf, col), col.size(), TINYGLTF_TARGET_ARRAY_BUFFER),
                                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, n, true);
  }
  return attributes;
}

// The index accessor of the given triangles (all of them, or one part's).
template <typename Index>
int add_indices_as(tinygltf::Model& model, std::vector<unsigned char>& buf, const Mesh& mesh,
                   const std::vector<std::uint32_t>& triangles, int component) {
  std::vector<Index> idx;
  idx.reserve(triangles.size() * 3);
  for (std::uint32_t t : triangles)
    for (std::uint32_t v : mesh.triangles[t]) idx.push_back(static_cast<Index>(v));
  return add_accessor(model, add_view(model, append(buf, idx), idx.size() * sizeof(Index), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                      component, TINYGLTF_TYPE_SCALAR, idx.size());
}

int add_indices(tinygltf::Model& model, std::vector<unsigned char>& buf, const Mesh& mesh,
                const std::vector<std::uint32_t>& triangles) {
  // 65535 is the primitive restart value, so 16-bit indices serve up to 65535 vertices.
  if (mesh.positions.size() < 65535)
    return add_indices_as<std::uint16_t>(model, buf, mesh, triangles, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  return add_indices_as<std::uint32_t>(model, buf, mesh, triangles, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
}

void use_extension(tinygltf::Model& model, const std::string& name) {
  if (std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), name) == model.extensionsUsed.end())
    model.extensionsUsed.push_back(name);
}

tinygltf::Value number_value(double x) { return tinygltf::Value(x); }

// The glTF material of a tagged part: the wet skin's PBR base with the part's own
// transmission, volume and index of refraction. The extensions are used, never required:
// a viewer without them draws the base colour, opaque.
tinygltf::Material part_material(tinygltf::Model& model, const Material& m, const GltfOptions& opt) {
  tinygltf::Material mat;
  mat.name = m.name;
  mat.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = m.roughness.value_or(opt.roughness);
  if (m.translucent()) {
    tinygltf::Value::Object transmission;
    transmission["transmissionFactor"] = number_value(m.transmission);
    mat.extensions["KHR_materials_transmission"] = tinygltf::Value(transmission);
    use_extension(model, "KHR_materials_transmission");
    if (m.thickness > 0) {
      tinygltf::Value::Object volume;
      volume["thicknessFactor"] = number_value(m.thickness * opt.metres_per_unit);
      if (m.attenuation_distance) volume["attenuationDistance"] = number_value(*m.attenuation_distance * opt.metres_per_unit);
      if (m.attenuation_colour) {
        const Colour& c = *m.attenuation_colour;
        volume["attenuationColor"] = tinygltf::Value(tinygltf::Value::Array{
            number_value(srgb_to_linear(c.r)), number_value(srgb_to_linear(c.g)), number_value(srgb_to_linear(c.b))});
      }
      mat.extensions["KHR_materials_volume"] = tinygltf::Value(volume);
      use_extension(model, "KHR_materials_volume");
    }
  }
  if (m.ior != 1.5) {
    tinygltf::Value::Object ior;
    ior["ior"] = number_value(m.ior);
    mat.extensions["KHR_materials_ior"] = tinygltf::Value(ior);
    use_extension(model, "KHR_materials_ior");
  }
  return mat;
}

// The materials of the whole file: 0 is the wet skin, every untagged part's; tagged parts
// add one each, shared between meshes where the tags are equal.
class Materials {
 public:
  explicit Materials(tinygltf::Model& model, const GltfOptions& opt) : model_(model), opt_(opt) {}
  int index_of(const std::optional<Material>& part) {
    if (!part) return 0;
    for (std::size_t i = 0; i < tagged_.size(); ++i)
      if (tagged_[i] == *part) return static_cast<int>(i + 1);
    tagged_.push_back(*part);
    model_.materials.push_back(part_material(model_, *part, opt_));
    return static_cast<int>(model_.materials.size() - 1);
  }

 private:
  tinygltf::Model& model_;
  const GltfOptions& opt_;
  std::vector<Material> tagged_;
};

// One glTF mesh and node per creature: one primitive per material part, all over the same
// vertex attributes, so the parts together are the one closed surface.
void add_mesh(tinygltf::Model& model, std::vector<unsigned char>& buf, const NamedMesh& nm, const GltfOptions& opt,
              Materials& materials) {
  const Mesh& mesh = nm.mesh;
  const std::map<std::string, int> attributes = add_vertex_attributes(model, buf, mesh, opt);
  const std::vector<std::vector<std::uint32_t>> parts = triangles_by_part(mesh);
  tinygltf::Mesh gm;
  gm.name = nm.name;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (parts[k].empty() && !mesh.parts.empty()) continue;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = mesh.parts.empty() ? 0 : materials.index_of(mesh.parts[k]);
    prim.attributes = attributes;
    prim.indices = add_indices(model, buf, mesh, parts[k]);
    gm.primitives.push_back(prim);
  }
  model.meshes.push_back(gm);
  tinygltf::Node node;
  node.name = nm.name;
  node.mesh = static_cast<int>(model.meshes.size() - 1);
  model.nodes.push_back(node);
}

tinygltf::Model build_model(const std::vector<NamedMesh>& nodes, const GltfOptions& opt) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = opt.generator;
  if (!opt.extras.empty()) {
    tinygltf::Value::Object extras;
    for (const auto& [k, v] : opt.extras) extras[k] = tinygltf::Value(v);
    model.asset.extras = tinygltf::Value(extras);
  }
  tinygltf::Material mat;
  mat.name = "wet_skin";
  mat.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = opt.roughness;
  if (opt.transmission) {
    tinygltf::Value::Object ext;
    ext["transmissionFactor"] = tinygltf::Value(opt.transmission_factor);
    mat.extensions["KHR_materials_transmission"] = tinygltf::Value(ext);
    use_extension(model, "KHR_materials_transmission");
  }
  model.materials.push_back(mat);

  tinygltf::Buffer buffer;
  tinygltf::Scene scene;
  scene.name = "reef";
  Materials materials(model, opt);
  for (const NamedMesh& nm : nodes) {
    add_mesh(model, buffer.data, nm, opt, materials);
    scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  while (buffer.data.size() % 4 != 0) buffer.data.push_back(0);
  model.buffers.push_back(buffer);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

std::vector<unsigned char> to_bytes(const std::string& s) { return {s.begin(), s.end()}; }

}  // namespace

GltfBytes encode_gltf(const std::vector<NamedMesh>& nodes, const GltfOptions& options, bool binary,
                      const std::string& bin_uri) {
  tinygltf::Model model = build_model(nodes, options);
  tinygltf::TinyGLTF writer;
  std::ostringstream os;
  writer.WriteGltfSceneToStream(&model, os, false, true);
  GltfBytes out;
  out.main = to_bytes(os.str());
  if (binary) return out;
  // tinygltf embeds buffers in a .gltf as base64: take the GLB's JSON chunk and point its
  // buffer at the .bin instead.
  const auto& glb = out.main;
  std::uint32_t json_len = 0;
  std::memcpy(&json_len, glb.data() + 12, 4);
  nlohmann::json j = nlohmann::json::parse(glb.begin() + 20, glb.begin() + 20 + json_len);
  j["buffers"][0]["uri"] = bin_uri;
  out.bin = model.buffers[0].data;
  out.main = to_bytes(j.dump(1));
  out.main.push_back('\n');
  return out;
}

Status write_gltf(const std::vector<NamedMesh>& nodes, const GltfOptions& options, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const bool binary = p.extension() != ".gltf";
  if (binary) return write_file_atomically(path, encode_gltf(nodes, options, true).main);
  const fs::path bin = fs::path(p).replace_extension(".bin");
  const GltfBytes bytes = encode_gltf(nodes, options, false, bin.filename().string());
  // The .bin first: a .gltf that exists always finds its complete buffer.
  if (Status s = write_file_atomically(bin.string(), bytes.bin); !s.ok()) return s;
  return write_file_atomically(path, bytes.main);
}

namespace {
template <typename T>
const T* accessor_data(const tinygltf::Model& m, int accessor_index, std::size_t& count, int& component) {
  const tinygltf::Accessor& a = m.accessors.at(accessor_index);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  count = a.count;
  component = a.componentType;
  return reinterpret_cast<const T*>(m.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset);
}
}  // namespace

namespace {

double number_in(const tinygltf::Value& object, const char* key, double fallback) {
  if (!object.IsObject() || !object.Has(key)) return fallback;
  const tinygltf::Value& v = object.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

const tinygltf::Value& extension(const tinygltf::Material& m, const char* name) {
  static const tinygltf::Value none;
  const auto it = m.extensions.find(name);
  return it == m.extensions.end() ? none : it->second;
}

// A file's material as a part's, in metres.
Material material_from(const tinygltf::Material& m) {
  Material out;
  out.name = m.name;
  out.roughness = m.pbrMetallicRoughness.roughnessFactor;
  out.transmission = number_in(extension(m, "KHR_materials_transmission"), "transmissionFactor", 0.0);
  const tinygltf::Value& volume = extension(m, "KHR_materials_volume");
  out.thickness = number_in(volume, "thicknessFactor", 0.0);
  if (volume.IsObject() && volume.Has("attenuationDistance"))
    out.attenuation_distance = number_in(volume, "attenuationDistance", 0.0);
  out.ior = number_in(extension(m, "KHR_materials_ior"), "ior", 1.5);
  return out;
}

double linear_to_srgb(double lin) { return lin <= 0.0031308 ? 12.92 * lin : 1.055 * std::pow(lin, 1 / 2.4) - 0.055; }

// Appends a primitive's vertices to the node's mesh; returns the index of its first one.
std::uint32_t append_vertices(const tinygltf::Model& model, const tinygltf::Primitive& prim, Mesh& mesh) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  std::size_t count = 0;
  int comp = 0;
  const float* pos = accessor_data<float>(model, prim.attributes.at("POSITION"), count, comp);
  for (std::size_t i = 0; i < count; ++i) mesh.positions.push_back({pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]});
  if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
    const float* n = accessor_data<float>(model, it->second, count, comp);
    for (std::size_t i = 0; i < count; ++i) mesh.normals.push_back({n[3 * i], n[3 * i + 1], n[3 * i + 2]});
  }
  if (auto it = prim.attributes.find("COLOR_0"); it != prim.attributes.end()) {
    const std::uint8_t* c = accessor_data<std::uint8_t>(model, it->second, count, comp);
    // Back to sRGB, the space Reef's colours live in.
    if (comp == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
      for (std::size_t i = 0; i < count; ++i)
        mesh.colours.push_back({linear_to_srgb(c[4 * i] / 255.0), linear_to_srgb(c[4 * i + 1] / 255.0),
                                linear_to_srgb(c[4 * i + 2] / 255.0)});
  }
  return base;
}

}  // namespace

Status read_gltf(const std::string& path, std::vector<NamedMesh>& out) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool binary = std::filesystem::path(path).extension() != ".gltf";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) return Status::error(StatusCode::io_error, "cannot read glTF '" + path + "': " + err);
  try {
    for (const tinygltf::Node& node : model.nodes) {
      if (node.mesh < 0) continue;
      // One mesh per node: its primitives (one per material part) merged back into one
      // surface. Primitives over the same POSITION accessor share their vertices.
      NamedMesh nm;
      nm.name = node.name;
      std::map<int, std::uint32_t> vertex_base;  // POSITION accessor -> first vertex in nm.mesh
      std::map<int, std::uint32_t> part_of;      // glTF material -> part
      for (const tinygltf::Primitive& prim : model.meshes.at(node.mesh).primitives) {
        const int position = prim.attributes.at("POSITION");
        auto [where, fresh] = vertex_base.try_emplace(position, 0u);
        if (fresh) where->second = append_vertices(model, prim, nm.mesh);
        const std::uint32_t base = where->second;
        const auto [it, added] = part_of.try_emplace(prim.material, static_cast<std::uint32_t>(nm.mesh.parts.size()));
        if (added)
          nm.mesh.parts.push_back(prim.material >= 0 ? std::optional<Material>(material_from(model.materials.at(prim.material)))
                                                     : std::nullopt);
        const std::uint32_t part = it->second;
        if (prim.indices < 0) continue;
        std::size_t count = 0;
        int comp = 0;
        const auto* raw = accessor_data<unsigned char>(model, prim.indices, count, comp);
        for (std::size_t i = 0; i + 2 < count; i += 3) {
          std::array<std::uint32_t, 3> t{};
          for (int k = 0; k < 3; ++k) {
            if (comp == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) t[k] = reinterpret_cast<const std::uint16_t*>(raw)[i + k];
            else if (comp == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) t[k] = reinterpret_cast<const std::uint32_t*>(raw)[i + k];
            else t[k] = raw[i + k];
            t[k] += base;
          }
          nm.mesh.triangles.push_back(t);
          nm.mesh.triangle_parts.push_back(part);
        }
      }
      if (!model.meshes.at(node.mesh).primitives.empty()) out.push_back(std::move(nm));
    }
  } catch (const std::out_of_range&) {
    return Status::error(StatusCode::io_error, "glTF '" + path + "' lacks a POSITION attribute or a buffer");
  }
  return Status::success();
}

}  // namespace reef
