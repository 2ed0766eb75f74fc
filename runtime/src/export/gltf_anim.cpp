// The animated .glb, written straight from its JSON and binary chunks (no tinygltf: the
// flipbook needs only meshes, nodes, materials and animations, and their layout is fixed
// here). Materials and primitives per part are the static export's.
#include "reef/export/gltf_anim.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "gltf_buffer.hpp"
#include "reef/io/atomic_file.hpp"
#include "reef/mesh/parts.hpp"

namespace reef {

namespace {

using ojson = nlohmann::ordered_json;

ojson views_json(const gltf::Buffer& b) {
  ojson out = ojson::array();
  for (const gltf::View& v : b.views) {
    ojson j{{"buffer", 0}, {"byteOffset", v.offset}, {"byteLength", v.length}};
    if (v.stride) j["byteStride"] = v.stride;
    if (v.target) j["target"] = v.target;
    out.push_back(j);
  }
  return out;
}

ojson accessors_json(const gltf::Buffer& b) {
  ojson out = ojson::array();
  for (const gltf::Accessor& a : b.accessors) {
    ojson j{{"bufferView", a.view}, {"componentType", a.component}, {"count", a.count}, {"type", gltf::type_name(a.width)}};
    if (a.normalized) j["normalized"] = true;
    if (!a.min.empty()) j["min"] = a.min;
    if (!a.max.empty()) j["max"] = a.max;
    out.push_back(j);
  }
  return out;
}

struct AddedMesh {
  ojson mesh;
  gltf::VertexAttributes attributes;
};

// One primitive per material part, all over the same vertex attributes, as in the static file.
AddedMesh add_mesh(gltf::Buffer& b, const Mesh& mesh, const std::string& name, const GltfOptions& opt,
                   gltf::MaterialTable& materials) {
  AddedMesh out;
  out.attributes = gltf::add_vertex_attributes(b, mesh, opt.metres_per_unit, opt.quantise);
  ojson attributes{{"POSITION", out.attributes.position}, {"NORMAL", out.attributes.normal}};
  if (out.attributes.colour >= 0) attributes["COLOR_0"] = out.attributes.colour;
  const std::vector<std::vector<std::uint32_t>> parts = triangles_by_part(mesh);
  ojson primitives = ojson::array();
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (parts[k].empty() && !mesh.parts.empty()) continue;
    const int material = mesh.parts.empty() ? 0 : materials.index_of(mesh.parts[k]);
    const int indices = gltf::add_indices(b, mesh, &parts[k]);
    primitives.push_back(ojson{{"attributes", attributes}, {"indices", indices}, {"material", material}, {"mode", 4}});
  }
  out.mesh = ojson{{"name", name}, {"primitives", primitives}};
  return out;
}

ojson material_json(const gltf::MaterialRecord& r) {
  // White, glTF's default base colour, is left out, as the static export leaves it.
  ojson m{{"name", r.name}, {"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", r.roughness}}}};
  if (r.transmission) m["extensions"]["KHR_materials_transmission"] = {{"transmissionFactor", *r.transmission}};
  if (r.thickness) {
    ojson volume{{"thicknessFactor", *r.thickness}};
    if (r.attenuation_distance) volume["attenuationDistance"] = *r.attenuation_distance;
    if (r.attenuation_colour) volume["attenuationColor"] = *r.attenuation_colour;
    m["extensions"]["KHR_materials_volume"] = volume;
  }
  if (r.ior) m["extensions"]["KHR_materials_ior"] = {{"ior", *r.ior}};
  return m;
}

// A float accessor of animation data (no buffer target), with min and max when asked.
int anim_accessor(gltf::Buffer& b, const std::vector<float>& data, int width, bool bounds) {
  const int a = b.accessor(b.view(data, 0), gltf::kFloat, width, data.size() / std::size_t(width));
  if (bounds) {
    for (int k = 0; k < width; ++k) {
      float mn = INFINITY, mx = -INFINITY;
      for (std::size_t i = std::size_t(k); i < data.size(); i += std::size_t(width)) {
        mn = std::min(mn, data[i]);
        mx = std::max(mx, data[i]);
      }
      b.accessors[std::size_t(a)].min.push_back(mn);
      b.accessors[std::size_t(a)].max.push_back(mx);
    }
  }
  return a;
}

}  // namespace

std::vector<unsigned char> encode_animated_glb(const Flipbook& book, const GltfOptions& opt) {
  gltf::Buffer w;
  ojson gltf;
  ojson asset{{"version", "2.0"}, {"generator", opt.generator}};
  if (!opt.extras.empty()) {
    ojson extras;
    for (const auto& [k, v] : opt.extras) extras[k] = v;
    asset["extras"] = extras;
  }
  gltf["asset"] = asset;
  gltf::MaterialTable materials(opt);
  ojson meshes = ojson::array(), nodes = ojson::array(), roots = ojson::array();
  const double mpu = opt.metres_per_unit;
  const std::size_t frames = book.times.size();

  struct Channel {
    int node;
    const char* path;  // "scale", "translation", "rotation"
    std::vector<float> values;  // per frame
    int width;
    bool step;
  };
  std::vector<Channel> channels;

  for (const FlipbookItem& item : book.items) {
    const int item_node = static_cast<int>(nodes.size());
    nodes.push_back(ojson{{"name", item.name}});
    roots.push_back(item_node);
    const bool rigid = item.translation.size() == frames && item.rotation.size() == frames && frames > 0;
    if (rigid) {
      Channel t{item_node, "translation", {}, 3, false}, r{item_node, "rotation", {}, 4, false};
      glm::dquat prev(1, 0, 0, 0);
      for (std::size_t f = 0; f < frames; ++f) {
        for (int k = 0; k < 3; ++k) t.values.push_back(static_cast<float>(item.translation[f][k] * mpu));
        glm::dquat q = glm::normalize(item.rotation[f]);
        if (glm::dot(q, prev) < 0) q = -q;  // the short way round between frames
        prev = q;
        for (double c : {q.x, q.y, q.z, q.w}) r.values.push_back(static_cast<float>(c));
      }
      nodes[item_node]["translation"] = {t.values[0], t.values[1], t.values[2]};
      nodes[item_node]["rotation"] = {r.values[0], r.values[1], r.values[2], r.values[3]};
      channels.push_back(std::move(t));
      channels.push_back(std::move(r));
    }
    ojson children = ojson::array();
    for (std::size_t m = 0; m < item.meshes.size(); ++m) {
      const std::string name = item.meshes.size() == 1 ? item.name + "_mesh" : item.name + "_mesh_" + std::to_string(m);
      AddedMesh added = add_mesh(w, item.meshes[m], name, opt, materials);
      meshes.push_back(std::move(added.mesh));
      ojson nj{{"name", name}, {"mesh", static_cast<int>(meshes.size() - 1)}};
      if (added.attributes.quantised) {
        const gltf::Dequantisation& dq = added.attributes.dequantisation;
        nj["translation"] = dq.translation;
        nj["scale"] = {dq.scale, dq.scale, dq.scale};
      }
      // The mesh's node holds only its way into the mesh's space (its dequantisation), so
      // that a reader may apply it; the visibility goes on a parent of its own.
      const int node = static_cast<int>(nodes.size());
      if (item.meshes.size() > 1) {
        ojson shown{{"name", name + "_shown"}, {"children", {node + 1}}};
        Channel s{node, "scale", {}, 3, true};
        for (std::size_t f = 0; f < frames; ++f) {
          const float v = item.frame_mesh[f] == m ? 1.0f : 0.0f;
          s.values.insert(s.values.end(), {v, v, v});
        }
        if (s.values[0] == 0.0f) shown["scale"] = {0.0, 0.0, 0.0};
        channels.push_back(std::move(s));
        nodes.push_back(shown);
      }
      nodes.push_back(nj);
      children.push_back(node);
    }
    nodes[item_node]["children"] = children;
  }

  ojson animations = ojson::array();
  for (const AnimationClip& clip : book.clips) {
    if (channels.empty() || clip.last >= frames || clip.first > clip.last) break;
    std::vector<float> times;
    for (std::size_t f = clip.first; f <= clip.last; ++f) times.push_back(static_cast<float>(book.times[f] - book.times[clip.first]));
    const int input = anim_accessor(w, times, 1, true);
    ojson samplers = ojson::array(), chans = ojson::array();
    for (const Channel& c : channels) {
      std::vector<float> out(c.values.begin() + std::ptrdiff_t(clip.first * std::size_t(c.width)),
                             c.values.begin() + std::ptrdiff_t((clip.last + 1) * std::size_t(c.width)));
      const int output = anim_accessor(w, out, c.width, false);
      samplers.push_back({{"input", input}, {"output", output}, {"interpolation", c.step ? "STEP" : "LINEAR"}});
      chans.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", c.node}, {"path", c.path}}}});
    }
    animations.push_back({{"name", clip.name}, {"samplers", samplers}, {"channels", chans}});
  }

  w.pad();
  ojson used = ojson::array();
  for (const std::string& e : materials.extensions()) used.push_back(e);
  // Integer attributes are not core glTF: a viewer that cannot read them must refuse the file.
  if (opt.quantise) used.push_back("KHR_mesh_quantization");
  if (!used.empty()) gltf["extensionsUsed"] = used;
  if (opt.quantise) gltf["extensionsRequired"] = ojson::array({"KHR_mesh_quantization"});
  gltf["scene"] = 0;
  gltf["scenes"] = ojson::array({ojson{{"name", "reef"}, {"nodes", roots}}});
  gltf["nodes"] = nodes;
  gltf["meshes"] = meshes;
  ojson material_list = ojson::array();
  for (const gltf::MaterialRecord& r : materials.records()) material_list.push_back(material_json(r));
  gltf["materials"] = material_list;
  if (!animations.empty()) gltf["animations"] = animations;
  gltf["accessors"] = accessors_json(w);
  gltf["bufferViews"] = views_json(w);
  gltf["buffers"] = ojson::array({ojson{{"byteLength", w.bin.size()}}});

  std::string text = gltf.dump();
  while (text.size() % 4 != 0) text.push_back(' ');
  std::vector<unsigned char> out;
  auto u32 = [&](std::uint32_t x) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<unsigned char>((x >> (8 * k)) & 0xff));
  };
  const std::uint32_t total = 12 + 8 + std::uint32_t(text.size()) + 8 + std::uint32_t(w.bin.size());
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(total);
  u32(std::uint32_t(text.size()));
  u32(0x4E4F534A);  // "JSON"
  out.insert(out.end(), text.begin(), text.end());
  u32(std::uint32_t(w.bin.size()));
  u32(0x004E4942);  // "BIN\0"
  out.insert(out.end(), w.bin.begin(), w.bin.end());
  return out;
}

Status write_animated_glb(const Flipbook& book, const GltfOptions& options, const std::string& path) {
  return write_file_atomically(path, encode_animated_glb(book, options));
}

}  // namespace reef
