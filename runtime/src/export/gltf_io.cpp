// The only translation unit that includes tinygltf.
#include <tiny_gltf.h>

#include <unistd.h>

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "gltf_buffer.hpp"
#include "reef/export/gltf.hpp"
#include "reef/export/gltf_stream.hpp"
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

// A placement in metres, as glTF moves a node: the same map, its translation scaled.
std::vector<double> node_matrix_in_metres(const mat4& placement, double mpu, const gltf::VertexAttributes& va) {
  mat4 m = placement;
  m[3] = glm::dvec4(vec3(m[3]) * mpu, 1.0);
  if (va.quantised) {
    const gltf::Dequantisation& dq = va.dequantisation;
    m = m * glm::scale(glm::translate(mat4(1.0), vec3(dq.translation[0], dq.translation[1], dq.translation[2])), vec3(dq.scale));
  }
  std::vector<double> out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out.push_back(m[c][r]);
  return out;
}

tinygltf::Value string_object(const std::map<std::string, std::string>& values) {
  tinygltf::Value::Object o;
  for (const auto& [k, v] : values) o[k] = tinygltf::Value(v);
  return tinygltf::Value(o);
}

// One glTF mesh per creature (unless its node reuses an earlier one's): one primitive per
// material part, all over the same vertex attributes, so the parts together are the one
// closed surface. Returns the mesh's attributes, for its node.
gltf::VertexAttributes add_mesh(tinygltf::Model& model, gltf::Buffer& buf, const NamedMesh& nm, const GltfOptions& opt,
                                gltf::MaterialTable& materials) {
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
  return va;
}

tinygltf::Node node_for(const NamedMesh& nm, int mesh, const gltf::VertexAttributes& va, const GltfOptions& opt) {
  tinygltf::Node node;
  node.name = nm.name;
  node.mesh = mesh;
  if (nm.placement) {
    node.matrix = node_matrix_in_metres(*nm.placement, opt.metres_per_unit, va);
  } else if (va.quantised) {
    const gltf::Dequantisation& dq = va.dequantisation;
    node.translation = {dq.translation[0], dq.translation[1], dq.translation[2]};
    node.scale = {dq.scale, dq.scale, dq.scale};
  }
  if (!nm.extras.empty()) node.extras = string_object(nm.extras);
  return node;
}

// The shared buffer's views and accessors as tinygltf's, in the same order.
void put_buffer(tinygltf::Model& model, gltf::Buffer& buf) {
  buf.pad();
  tinygltf::Buffer buffer;
  buffer.data = std::move(buf.bin);  // the buffer is done: one copy of the bytes fewer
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

tinygltf::Model start_model(const std::string& generator, const std::map<std::string, std::string>& extras) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = generator;
  if (!extras.empty()) model.asset.extras = string_object(extras);
  return model;
}

// Materials, buffer, extensions and the one scene over every node, in that order.
void finish_model(tinygltf::Model& model, gltf::Buffer& buffer, const gltf::MaterialTable& materials, bool quantised) {
  for (const gltf::MaterialRecord& r : materials.records()) model.materials.push_back(to_tinygltf(r));
  for (const std::string& e : materials.extensions()) use_extension(model, e);
  put_buffer(model, buffer);
  if (quantised) {
    use_extension(model, "KHR_mesh_quantization");
    model.extensionsRequired.push_back("KHR_mesh_quantization");
  }
  tinygltf::Scene scene;
  scene.name = "reef";
  for (std::size_t i = 0; i < model.nodes.size(); ++i) scene.nodes.push_back(static_cast<int>(i));
  model.scenes.push_back(scene);
  model.defaultScene = 0;
}

// A file's glTF records as its nodes are added, each node's mesh written to the buffer
// unless it reuses an earlier node's.
struct ModelUnderWay {
  tinygltf::Model model;
  gltf::Buffer buffer;
  gltf::MaterialTable materials;
  std::vector<std::pair<int, gltf::VertexAttributes>> meshes;  // each node's mesh
  const GltfOptions& opt;
  explicit ModelUnderWay(const GltfOptions& o) : model(start_model(o.generator, o.extras)), materials(o), opt(o) {}
  void add(const NamedMesh& nm) {
    const std::size_t i = meshes.size();
    if (nm.mesh_of && *nm.mesh_of < i) {
      const std::pair<int, gltf::VertexAttributes> shown = meshes[*nm.mesh_of];
      meshes.push_back(shown);
    } else {
      const gltf::VertexAttributes va = add_mesh(model, buffer, nm, opt, materials);
      meshes.emplace_back(static_cast<int>(model.meshes.size() - 1), va);
    }
    model.nodes.push_back(node_for(nm, meshes.back().first, meshes.back().second, opt));
  }
  void finish() { finish_model(model, buffer, materials, opt.quantise); }
};

tinygltf::Model build_model(const std::vector<NamedMesh>& nodes, const GltfOptions& opt) {
  ModelUnderWay m(opt);
  for (const NamedMesh& nm : nodes) m.add(nm);
  m.finish();
  return std::move(m.model);
}

std::vector<unsigned char> to_bytes(const std::string& s) { return {s.begin(), s.end()}; }

std::string glb_text(tinygltf::Model& model) {
  tinygltf::TinyGLTF writer;
  std::ostringstream os;
  writer.WriteGltfSceneToStream(&model, os, false, true);
  return os.str();
}

nlohmann::json json_chunk(const std::string& glb) {
  std::uint32_t json_len = 0;
  std::memcpy(&json_len, glb.data() + 12, 4);
  return nlohmann::json::parse(glb.begin() + 20, glb.begin() + 20 + json_len);
}

// tinygltf embeds buffers in a .gltf as base64: the GLB's JSON chunk, its buffer pointed at
// the .bin instead.
std::vector<unsigned char> gltf_text(nlohmann::json j, const std::string& bin_uri) {
  j["buffers"][0]["uri"] = bin_uri;
  std::vector<unsigned char> out = to_bytes(j.dump(1));
  out.push_back('\n');
  return out;
}

GltfBytes model_bytes(tinygltf::Model& model, bool binary, const std::string& bin_uri) {
  GltfBytes out;
  const std::string glb = glb_text(model);
  if (binary) {
    out.main = to_bytes(glb);
    return out;
  }
  out.bin = model.buffers[0].data;
  out.main = gltf_text(json_chunk(glb), bin_uri);
  return out;
}

template <class Sink>
void put_u32(Sink& f, std::uint32_t x) {
  unsigned char b[4];
  std::memcpy(b, &x, 4);  // glTF is little-endian, as every machine Reef builds on
  f.append(b);
}

std::map<std::string, std::string> strings_of(const tinygltf::Value& v) {
  std::map<std::string, std::string> out;
  if (!v.IsObject()) return out;
  for (const std::string& k : v.Keys())
    if (v.Get(k).IsString()) out[k] = v.Get(k).Get<std::string>();
  return out;
}

std::optional<double> optional_number(const tinygltf::Value& object, const char* key) {
  if (!object.IsObject() || !object.Has(key) || !object.Get(key).IsNumber()) return std::nullopt;
  return object.Get(key).GetNumberAsDouble();
}

const tinygltf::Value& extension_of(const tinygltf::Material& m, const char* name) {
  static const tinygltf::Value none;
  const auto it = m.extensions.find(name);
  return it == m.extensions.end() ? none : it->second;
}

// A material as to_tinygltf wrote it, back as its record.
gltf::MaterialRecord record_of(const tinygltf::Material& m) {
  gltf::MaterialRecord r;
  r.name = m.name;
  r.roughness = m.pbrMetallicRoughness.roughnessFactor;
  r.transmission = optional_number(extension_of(m, "KHR_materials_transmission"), "transmissionFactor");
  const tinygltf::Value& volume = extension_of(m, "KHR_materials_volume");
  r.thickness = optional_number(volume, "thicknessFactor");
  r.attenuation_distance = optional_number(volume, "attenuationDistance");
  if (volume.IsObject() && volume.Has("attenuationColor")) {
    const tinygltf::Value& c = volume.Get("attenuationColor");
    if (c.IsArray() && c.ArrayLen() == 3)
      r.attenuation_colour = std::array<double, 3>{c.Get(0).GetNumberAsDouble(), c.Get(1).GetNumberAsDouble(), c.Get(2).GetNumberAsDouble()};
  }
  r.ior = optional_number(extension_of(m, "KHR_materials_ior"), "ior");
  return r;
}

// One accessor of a part and its view's bytes, appended as add_vertex_attributes and
// add_indices append theirs.
int copy_accessor(const tinygltf::Model& from, int index, gltf::Buffer& buf) {
  const tinygltf::Accessor& a = from.accessors.at(std::size_t(index));
  const tinygltf::BufferView& v = from.bufferViews.at(std::size_t(a.bufferView));
  const std::vector<unsigned char>& data = from.buffers.at(std::size_t(v.buffer)).data;
  if (v.byteOffset + v.byteLength > data.size()) throw std::out_of_range("buffer view");
  const std::vector<unsigned char> bytes(data.begin() + std::ptrdiff_t(v.byteOffset),
                                         data.begin() + std::ptrdiff_t(v.byteOffset + v.byteLength));
  const int view = buf.view(bytes, v.target, v.byteStride);
  const int width = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
  const int out = buf.accessor(view, a.componentType, width, a.count, a.normalized);
  buf.accessors[std::size_t(out)].min = a.minValues;
  buf.accessors[std::size_t(out)].max = a.maxValues;
  return out;
}

// A part's mesh appended as add_mesh appends one: its accessors in their order, its
// materials through the table.
int copy_mesh(const tinygltf::Model& from, int index, tinygltf::Model& model, gltf::Buffer& buf, gltf::MaterialTable& materials) {
  const tinygltf::Mesh& m = from.meshes.at(std::size_t(index));
  std::set<int> used;
  for (const tinygltf::Primitive& p : m.primitives) {
    for (const auto& [name, a] : p.attributes) used.insert(a);
    if (p.indices >= 0) used.insert(p.indices);
  }
  std::map<int, int> moved;
  for (int a : used) moved[a] = copy_accessor(from, a, buf);
  tinygltf::Mesh gm;
  gm.name = m.name;
  for (const tinygltf::Primitive& p : m.primitives) {
    tinygltf::Primitive prim;
    prim.mode = p.mode;
    prim.material = p.material <= 0 ? p.material : materials.index_of(record_of(from.materials.at(std::size_t(p.material))));
    for (const auto& [name, a] : p.attributes) prim.attributes[name] = moved.at(a);
    prim.indices = p.indices >= 0 ? moved.at(p.indices) : -1;
    gm.primitives.push_back(prim);
  }
  model.meshes.push_back(gm);
  return static_cast<int>(model.meshes.size() - 1);
}

const tinygltf::Model& model_of(const GltfPart& part) { return *static_cast<const tinygltf::Model*>(part.model.get()); }

}  // namespace

Mesh moved_mesh(Mesh m, const mat4& p) {
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(p)));
  for (vec3& v : m.positions) v = vec3(p * glm::dvec4(v, 1.0));
  for (vec3& n : m.normals) n = glm::normalize(normal_matrix * n);
  return m;
}

Mesh placed_mesh(const std::vector<NamedMesh>& nodes, std::size_t i) {
  const NamedMesh& nm = nodes.at(i);
  const Mesh& m = nm.mesh_of ? nodes.at(*nm.mesh_of).mesh : nm.mesh;
  return nm.placement ? moved_mesh(m, *nm.placement) : m;
}

GltfBytes encode_gltf(const std::vector<NamedMesh>& nodes, const GltfOptions& options, bool binary,
                      const std::string& bin_uri) {
  tinygltf::Model model = build_model(nodes, options);
  return model_bytes(model, binary, bin_uri);
}

Status read_gltf_part(const std::vector<unsigned char>& glb, GltfPart& out) {
  auto model = std::make_shared<tinygltf::Model>();
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (!loader.LoadBinaryFromMemory(model.get(), &err, &warn, glb.data(), static_cast<unsigned int>(glb.size())))
    return Status::error(StatusCode::invalid_argument, "not a glTF binary: " + err);
  out.generator = model->asset.generator;
  out.extras = strings_of(model->asset.extras);
  out.node_extras.clear();
  for (const tinygltf::Node& n : model->nodes) out.node_extras.push_back(strings_of(n.extras));
  out.model = std::move(model);
  return Status::success();
}

GltfBytes assemble_gltf(const std::vector<GltfPart>& parts, const std::vector<GltfPick>& picks, const std::string& generator,
                        const std::map<std::string, std::string>& extras, bool binary, const std::string& bin_uri) {
  tinygltf::Model model = start_model(generator, extras);
  gltf::Buffer buffer;
  const tinygltf::Model& first = model_of(parts.at(0));
  gltf::MaterialTable materials(record_of(first.materials.at(0)));
  const bool quantised = std::find(first.extensionsRequired.begin(), first.extensionsRequired.end(), "KHR_mesh_quantization") !=
                         first.extensionsRequired.end();
  std::map<std::pair<std::size_t, int>, int> meshes;  // (part, its mesh) -> this file's
  for (const GltfPick& pick : picks) {
    const tinygltf::Model& from = model_of(parts.at(pick.part));
    const tinygltf::Node& n = from.nodes.at(pick.node);
    auto [it, fresh] = meshes.try_emplace({pick.part, n.mesh}, 0);
    if (fresh) it->second = copy_mesh(from, n.mesh, model, buffer, materials);
    tinygltf::Node node;
    node.name = n.name;
    node.mesh = it->second;
    node.matrix = n.matrix;
    node.translation = n.translation;
    node.rotation = n.rotation;
    node.scale = n.scale;
    model.nodes.push_back(node);
  }
  finish_model(model, buffer, materials, quantised);
  return model_bytes(model, binary, bin_uri);
}

struct GltfStream::State {
  std::string path, bin_path, bin_uri;
  bool binary;
  GltfOptions opt;
  ModelUnderWay model;
  AtomicFile bin;  // a .glb's binary chunk (never named: copied into the file at the end), or the .bin
  State(const std::string& p, bool b, const std::string& bp, const GltfOptions& o)
      : path(p), bin_path(bp), bin_uri(std::filesystem::path(bp).filename().string()), binary(b), opt(o), model(opt),
        bin(bp) {}
  void flush() { bin.append(model.buffer.take_bytes()); }
};

namespace {
// Where standard output's binary chunk gathers: $TMPDIR, else /tmp.
std::string temporary_folder() {
  const char* t = std::getenv("TMPDIR");
  return t && *t ? t : "/tmp";
}

// The GLB's framing as tinygltf writes it: the JSON chunk padded with spaces, the binary
// chunk (none when empty) with zeros.
template <class Sink>
Status write_glb(Sink& out, const std::string& name, const std::string& text, const AtomicFile& bin, std::size_t length) {
  const std::uint32_t text_pad = (4 - text.size() % 4) % 4, bin_pad = (4 - length % 4) % 4;
  const std::size_t total = 12 + 8 + text.size() + text_pad + (length ? 8 + length + bin_pad : 0);
  if (total > 0xffffffffu) return Status::error(StatusCode::io_error, "cannot write '" + name + "': over 4 GiB, the most a .glb holds");
  out.append(std::span(reinterpret_cast<const unsigned char*>("glTF"), 4));
  put_u32(out, 2);
  put_u32(out, std::uint32_t(total));
  put_u32(out, std::uint32_t(text.size() + text_pad));
  put_u32(out, 0x4E4F534A);  // JSON
  out.append(std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()));
  out.append(std::vector<unsigned char>(text_pad, ' '));
  if (length) {
    put_u32(out, std::uint32_t(length + bin_pad));
    put_u32(out, 0x004E4942);  // BIN
    out.append_file(bin);
    out.append(std::vector<unsigned char>(bin_pad, 0));
  }
  return out.commit();
}
}  // namespace

GltfStream::GltfStream(const std::string& path, const GltfOptions& options) {
  // Without regard to case, as reefc's writer table reads a name: x.GLTF is text.
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const bool binary = path == "-" || ext != ".gltf";
  const std::string bin = path == "-" ? (std::filesystem::path(temporary_folder()) / "reef-stdout.glb").string()
                          : binary   ? path
                                     : std::filesystem::path(path).replace_extension(".bin").string();
  s_ = std::make_unique<State>(path, binary, bin, options);
}

GltfStream::~GltfStream() = default;

Status GltfStream::status() const { return s_->bin.status(); }

void GltfStream::add(const NamedMesh& node) {
  s_->model.add(node);
  s_->flush();
}

Status GltfStream::finish() {
  State& s = *s_;
  s.model.buffer.pad();
  s.flush();
  s.model.finish();  // the model's buffer is empty: its bytes are in s.bin
  if (!s.bin.status().ok()) return s.bin.status();
  nlohmann::json j = json_chunk(glb_text(s.model.model));
  const std::size_t length = s.model.buffer.size();
  j["buffers"][0]["byteLength"] = length;
  if (!s.binary) {
    if (Status st = s.bin.commit(); !st.ok()) return st;  // the .bin first, as write_gltf
    return write_file_atomically(s.path, gltf_text(std::move(j), s.bin_uri));
  }
  const std::string text = j.dump();
  if (s.path == "-") {
    DescriptorSink out(STDOUT_FILENO, "standard output");
    return write_glb(out, s.path, text, s.bin, length);
  }
  AtomicFile out(s.path);
  return write_glb(out, s.path, text, s.bin, length);
}

std::string GltfStream::companion() const { return s_->binary ? std::string() : s_->bin_path; }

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
