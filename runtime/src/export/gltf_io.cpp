// The only translation unit that includes tinygltf.
#include <tiny_gltf.h>

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gltf_buffer.hpp"
#include "reef/export/gltf.hpp"
#include "reef/io/atomic_file.hpp"
#include "reef/mesh/parts.hpp"

namespace reef {

namespace {

void use_extension(tinygltf::Model& model, const std::string& name) {
  if (std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), name) == model.extensionsUsed.end())
    model.extensionsUsed.push_back(name);
}

tinygltf::Value number_value(double x) { return tinygltf::Value(x); }

tinygltf::Material to_tinygltf(const gltf::MaterialRecord& r) {
  tinygltf::Material mat;
  mat.name = r.name;
  mat.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = r.roughness;
  if (r.transmission) {
    tinygltf::Value::Object transmission;
    transmission["transmissionFactor"] = number_value(*r.transmission);
    mat.extensions["KHR_materials_transmission"] = tinygltf::Value(transmission);
  }
  if (r.thickness) {
    tinygltf::Value::Object volume;
    volume["thicknessFactor"] = number_value(*r.thickness);
    if (r.attenuation_distance) volume["attenuationDistance"] = number_value(*r.attenuation_distance);
    if (r.attenuation_colour) {
      const auto& c = *r.attenuation_colour;
      volume["attenuationColor"] = tinygltf::Value(tinygltf::Value::Array{number_value(c[0]), number_value(c[1]), number_value(c[2])});
    }
    mat.extensions["KHR_materials_volume"] = tinygltf::Value(volume);
  }
  if (r.ior) {
    tinygltf::Value::Object ior;
    ior["ior"] = number_value(*r.ior);
    mat.extensions["KHR_materials_ior"] = tinygltf::Value(ior);
  }
  return mat;
}

// One glTF mesh and node per creature: one primitive per material part, all over the same
// vertex attributes, so the parts together are the one closed surface.
void add_mesh(tinygltf::Model& model, gltf::Buffer& buf, const NamedMesh& nm, const GltfOptions& opt, gltf::MaterialTable& materials) {
  const Mesh& mesh = nm.mesh;
  const gltf::VertexAttributes va = gltf::add_vertex_attributes(buf, mesh, opt.metres_per_unit, opt.quantise);
  std::map<std::string, int> attributes{{"POSITION", va.position}, {"NORMAL", va.normal}};
  if (va.colour >= 0) attributes["COLOR_0"] = va.colour;
  const std::vector<std::vector<std::uint32_t>> parts = triangles_by_part(mesh);
  tinygltf::Mesh gm;
  gm.name = nm.name;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (parts[k].empty() && !mesh.parts.empty()) continue;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = mesh.parts.empty() ? 0 : materials.index_of(mesh.parts[k]);
    prim.attributes = attributes;
    prim.indices = gltf::add_indices(buf, mesh, &parts[k]);
    gm.primitives.push_back(prim);
  }
  model.meshes.push_back(gm);
  tinygltf::Node node;
  node.name = nm.name;
  node.mesh = static_cast<int>(model.meshes.size() - 1);
  if (va.quantised) {
    const gltf::Dequantisation& dq = va.dequantisation;
    node.translation = {dq.translation[0], dq.translation[1], dq.translation[2]};
    node.scale = {dq.scale, dq.scale, dq.scale};
  }
  model.nodes.push_back(node);
}

// The shared buffer's views and accessors as tinygltf's, in the same order.
void put_buffer(tinygltf::Model& model, gltf::Buffer& buf) {
  buf.pad();
  tinygltf::Buffer buffer;
  buffer.data = buf.bin;
  model.buffers.push_back(buffer);
  for (const gltf::View& v : buf.views) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = v.offset;
    view.byteLength = v.length;
    view.byteStride = v.stride;
    view.target = v.target;
    model.bufferViews.push_back(view);
  }
  for (const gltf::Accessor& x : buf.accessors) {
    tinygltf::Accessor a;
    a.bufferView = x.view;
    a.byteOffset = 0;
    a.componentType = x.component;
    a.type = x.width == 1 ? TINYGLTF_TYPE_SCALAR : x.width == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4;
    a.count = x.count;
    a.normalized = x.normalized;
    a.minValues = x.min;
    a.maxValues = x.max;
    model.accessors.push_back(a);
  }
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

  gltf::Buffer buffer;
  tinygltf::Scene scene;
  scene.name = "reef";
  gltf::MaterialTable materials(opt);
  for (const NamedMesh& nm : nodes) {
    add_mesh(model, buffer, nm, opt, materials);
    scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  for (const gltf::MaterialRecord& r : materials.records()) model.materials.push_back(to_tinygltf(r));
  for (const std::string& e : materials.extensions()) use_extension(model, e);
  put_buffer(model, buffer);
  if (opt.quantise) {
    use_extension(model, "KHR_mesh_quantization");
    model.extensionsRequired.push_back("KHR_mesh_quantization");
  }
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

// An attribute's values as doubles, `width` per element: floats as they are, integers
// normalised when the accessor says so (KHR_mesh_quantization's rule for signed ones).
std::vector<double> attribute_values(const tinygltf::Model& m, int accessor_index) {
  const tinygltf::Accessor& a = m.accessors.at(accessor_index);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  const int width = tinygltf::GetNumComponentsInType(a.type);
  const int size = tinygltf::GetComponentSizeInBytes(a.componentType);
  if (width < 1 || size < 1) throw std::out_of_range("accessor type");
  const std::size_t stride = v.byteStride ? v.byteStride : std::size_t(width * size);
  const std::vector<unsigned char>& data = m.buffers.at(v.buffer).data;
  const std::size_t base = v.byteOffset + a.byteOffset;
  if (a.count && base + (a.count - 1) * stride + std::size_t(width * size) > data.size()) throw std::out_of_range("accessor");
  std::vector<double> out;
  out.reserve(a.count * std::size_t(width));
  for (std::size_t i = 0; i < a.count; ++i)
    for (int k = 0; k < width; ++k) {
      const unsigned char* p = data.data() + base + i * stride + std::size_t(k * size);
      auto as = [&](auto zero, double unit) {
        decltype(zero) x;
        std::memcpy(&x, p, sizeof x);
        return a.normalized ? std::max(double(x) / unit, -1.0) : double(x);
      };
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: out.push_back(as(float{}, 1.0)); break;
        case TINYGLTF_COMPONENT_TYPE_BYTE: out.push_back(as(std::int8_t{}, 127.0)); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out.push_back(as(std::uint8_t{}, 255.0)); break;
        case TINYGLTF_COMPONENT_TYPE_SHORT: out.push_back(as(std::int16_t{}, 32767.0)); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: out.push_back(as(std::uint16_t{}, 65535.0)); break;
        default: throw std::out_of_range("component type");
      }
    }
  return out;
}

// A node's own transform (not its parents'): a quantised mesh's dequantisation.
mat4 node_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[std::size_t(4 * c + r)];
    return m;
  }
  mat4 m(1.0);
  if (n.translation.size() == 3) m = glm::translate(m, vec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) m = m * glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) m = glm::scale(m, vec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

// Appends a primitive's vertices to the node's mesh, moved by the node's own transform;
// returns the index of its first one.
std::uint32_t append_vertices(const tinygltf::Model& model, const tinygltf::Primitive& prim, const mat4& to_mesh, Mesh& mesh) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  const std::vector<double> pos = attribute_values(model, prim.attributes.at("POSITION"));
  for (std::size_t i = 0; i + 2 < pos.size(); i += 3) mesh.positions.push_back(vec3(to_mesh * glm::dvec4(pos[i], pos[i + 1], pos[i + 2], 1.0)));
  if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(to_mesh)));
    const bool identity = to_mesh == mat4(1.0);
    const std::vector<double> n = attribute_values(model, it->second);
    for (std::size_t i = 0; i + 2 < n.size(); i += 3) {
      const vec3 raw(n[i], n[i + 1], n[i + 2]);
      // An integer normal is unit to its quantum only: renormalised, as a renderer does.
      const bool exact = identity && model.accessors.at(it->second).componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
      mesh.normals.push_back(exact ? raw : glm::normalize(normal_matrix * raw));
    }
  }
  if (auto it = prim.attributes.find("COLOR_0"); it != prim.attributes.end()) {
    // Back to sRGB, the space Reef's colours live in.
    if (model.accessors.at(it->second).componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
      const std::vector<double> c = attribute_values(model, it->second);
      const double unit = model.accessors.at(it->second).normalized ? 1.0 : 1.0 / 255.0;
      const std::size_t w = std::size_t(tinygltf::GetNumComponentsInType(model.accessors.at(it->second).type));
      for (std::size_t i = 0; i + w - 1 < c.size(); i += w)
        mesh.colours.push_back({linear_to_srgb(c[i] * unit), linear_to_srgb(c[i + 1] * unit), linear_to_srgb(c[i + 2] * unit)});
    }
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
        if (fresh) where->second = append_vertices(model, prim, node_matrix(node), nm.mesh);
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
