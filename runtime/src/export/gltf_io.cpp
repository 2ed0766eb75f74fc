// The only translation unit that includes tinygltf.
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "reef/export/gltf.hpp"
#include "reef/io/atomic_file.hpp"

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

void add_mesh(tinygltf::Model& model, std::vector<unsigned char>& buf, const NamedMesh& nm, const GltfOptions& opt,
              int material) {
  const Mesh& mesh = nm.mesh;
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
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.material = material;

  const int pos_acc = add_accessor(model, add_view(model, append(buf, pos), pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  model.accessors[pos_acc].minValues = lo;
  model.accessors[pos_acc].maxValues = hi;
  prim.attributes["POSITION"] = pos_acc;
  prim.attributes["NORMAL"] = add_accessor(model, add_view(model, append(buf, nor), nor.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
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
    prim.attributes["COLOR_0"] = add_accessor(model, add_view(model, append(buf, col), col.size(), TINYGLTF_TARGET_ARRAY_BUFFER),
                                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, n, true);
  }
  // 65535 is the primitive restart value, so 16-bit indices serve up to 65535 vertices.
  const std::size_t index_count = mesh.triangles.size() * 3;
  if (n < 65535) {
    std::vector<std::uint16_t> idx;
    idx.reserve(index_count);
    for (const auto& t : mesh.triangles) for (std::uint32_t v : t) idx.push_back(static_cast<std::uint16_t>(v));
    prim.indices = add_accessor(model, add_view(model, append(buf, idx), idx.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, index_count);
  } else {
    std::vector<std::uint32_t> idx;
    idx.reserve(index_count);
    for (const auto& t : mesh.triangles) for (std::uint32_t v : t) idx.push_back(v);
    prim.indices = add_accessor(model, add_view(model, append(buf, idx), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, index_count);
  }
  tinygltf::Mesh gm;
  gm.name = nm.name;
  gm.primitives.push_back(prim);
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
    model.extensionsUsed.push_back("KHR_materials_transmission");
  }
  model.materials.push_back(mat);

  tinygltf::Buffer buffer;
  tinygltf::Scene scene;
  scene.name = "reef";
  for (const NamedMesh& nm : nodes) {
    add_mesh(model, buffer.data, nm, opt, 0);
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
      for (const tinygltf::Primitive& prim : model.meshes.at(node.mesh).primitives) {
        NamedMesh nm;
        nm.name = node.name;
        std::size_t count = 0;
        int comp = 0;
        const float* pos = accessor_data<float>(model, prim.attributes.at("POSITION"), count, comp);
        for (std::size_t i = 0; i < count; ++i) nm.mesh.positions.push_back({pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]});
        if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
          const float* n = accessor_data<float>(model, it->second, count, comp);
          for (std::size_t i = 0; i < count; ++i) nm.mesh.normals.push_back({n[3 * i], n[3 * i + 1], n[3 * i + 2]});
        }
        if (auto it = prim.attributes.find("COLOR_0"); it != prim.attributes.end()) {
          const std::uint8_t* c = accessor_data<std::uint8_t>(model, it->second, count, comp);
          // Back to sRGB, the space Reef's colours live in.
          auto srgb = [](double lin) { return lin <= 0.0031308 ? 12.92 * lin : 1.055 * std::pow(lin, 1 / 2.4) - 0.055; };
          if (comp == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
            for (std::size_t i = 0; i < count; ++i)
              nm.mesh.colours.push_back({srgb(c[4 * i] / 255.0), srgb(c[4 * i + 1] / 255.0), srgb(c[4 * i + 2] / 255.0)});
        }
        if (prim.indices >= 0) {
          const auto* raw = accessor_data<unsigned char>(model, prim.indices, count, comp);
          for (std::size_t i = 0; i + 2 < count; i += 3) {
            std::array<std::uint32_t, 3> t{};
            for (int k = 0; k < 3; ++k) {
              if (comp == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) t[k] = reinterpret_cast<const std::uint16_t*>(raw)[i + k];
              else if (comp == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) t[k] = reinterpret_cast<const std::uint32_t*>(raw)[i + k];
              else t[k] = raw[i + k];
            }
            nm.mesh.triangles.push_back(t);
          }
        }
        out.push_back(std::move(nm));
      }
    }
  } catch (const std::out_of_range&) {
    return Status::error(StatusCode::io_error, "glTF '" + path + "' lacks a POSITION attribute or a buffer");
  }
  return Status::success();
}

}  // namespace reef
