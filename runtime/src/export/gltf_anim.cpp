// The animated .glb, written straight from its JSON and binary chunks (no tinygltf: the
// flipbook needs only meshes, nodes and animations, and their layout is fixed here).
#include "reef/export/gltf_anim.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "reef/attr/colour.hpp"
#include "reef/io/atomic_file.hpp"

namespace reef {

namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr int kFloat = 5126, kUShort = 5123, kUInt = 5125, kUByte = 5121;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

struct Writer {
  std::vector<unsigned char> bin;
  ojson views = ojson::array(), accessors = ojson::array();

  template <typename T>
  int view(const std::vector<T>& data, int target) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    const std::size_t offset = bin.size();
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    bin.insert(bin.end(), bytes, bytes + data.size() * sizeof(T));
    ojson v{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", data.size() * sizeof(T)}};
    if (target) v["target"] = target;
    views.push_back(v);
    return static_cast<int>(views.size() - 1);
  }
  int accessor(int view, int component, const char* type, std::size_t count, bool normalized = false) {
    ojson a{{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}};
    if (normalized) a["normalized"] = true;
    accessors.push_back(a);
    return static_cast<int>(accessors.size() - 1);
  }
};

std::uint8_t to_byte(double linear) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(linear, 0.0, 1.0) * 255.0));
}

ojson add_mesh(Writer& w, const Mesh& mesh, const std::string& name, double mpu) {
  const std::size_t n = mesh.positions.size();
  std::vector<float> pos(3 * n), nor(3 * n);
  ojson lo = ojson::array(), hi = ojson::array();
  std::array<double, 3> mn{INFINITY, INFINITY, INFINITY}, mx{-INFINITY, -INFINITY, -INFINITY};
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      const float v = static_cast<float>(mesh.positions[i][k] * mpu);
      pos[3 * i + k] = v;
      mn[k] = std::min(mn[k], double(v));
      mx[k] = std::max(mx[k], double(v));
    }
    glm::vec3 nv = i < mesh.normals.size() ? glm::vec3(mesh.normals[i]) : glm::vec3(0, 1, 0);
    nv = glm::length(nv) > 0 ? glm::normalize(nv) : glm::vec3(0, 1, 0);
    for (int k = 0; k < 3; ++k) nor[3 * i + k] = nv[k];
  }
  for (int k = 0; k < 3; ++k) {
    lo.push_back(mn[k]);
    hi.push_back(mx[k]);
  }
  ojson attributes;
  const int pa = w.accessor(w.view(pos, kArrayBuffer), kFloat, "VEC3", n);
  w.accessors[pa]["min"] = lo;
  w.accessors[pa]["max"] = hi;
  attributes["POSITION"] = pa;
  attributes["NORMAL"] = w.accessor(w.view(nor, kArrayBuffer), kFloat, "VEC3", n);
  if (mesh.colours.size() == n) {
    std::vector<std::uint8_t> col(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const Colour& c = mesh.colours[i];
      col[4 * i + 0] = to_byte(srgb_to_linear(c.r));
      col[4 * i + 1] = to_byte(srgb_to_linear(c.g));
      col[4 * i + 2] = to_byte(srgb_to_linear(c.b));
      col[4 * i + 3] = 255;
    }
    attributes["COLOR_0"] = w.accessor(w.view(col, kArrayBuffer), kUByte, "VEC4", n, true);
  }
  int indices = 0;
  const std::size_t count = mesh.triangles.size() * 3;
  if (n < 65535) {
    std::vector<std::uint16_t> idx;
    idx.reserve(count);
    for (const auto& t : mesh.triangles) for (std::uint32_t v : t) idx.push_back(static_cast<std::uint16_t>(v));
    indices = w.accessor(w.view(idx, kElementArrayBuffer), kUShort, "SCALAR", count);
  } else {
    std::vector<std::uint32_t> idx;
    idx.reserve(count);
    for (const auto& t : mesh.triangles) for (std::uint32_t v : t) idx.push_back(v);
    indices = w.accessor(w.view(idx, kElementArrayBuffer), kUInt, "SCALAR", count);
  }
  return ojson{{"name", name},
               {"primitives", ojson::array({ojson{{"attributes", attributes}, {"indices", indices}, {"material", 0}, {"mode", 4}}})}};
}

// A float accessor of animation data (no buffer target), with min and max when asked.
int anim_accessor(Writer& w, const std::vector<float>& data, const char* type, int width, bool bounds) {
  const int a = w.accessor(w.view(data, 0), kFloat, type, data.size() / std::size_t(width));
  if (bounds) {
    ojson lo = ojson::array(), hi = ojson::array();
    for (int k = 0; k < width; ++k) {
      float mn = INFINITY, mx = -INFINITY;
      for (std::size_t i = std::size_t(k); i < data.size(); i += std::size_t(width)) {
        mn = std::min(mn, data[i]);
        mx = std::max(mx, data[i]);
      }
      lo.push_back(mn);
      hi.push_back(mx);
    }
    w.accessors[a]["min"] = lo;
    w.accessors[a]["max"] = hi;
  }
  return a;
}

}  // namespace

std::vector<unsigned char> encode_animated_glb(const Flipbook& book, const GltfOptions& opt) {
  Writer w;
  ojson gltf;
  ojson asset{{"version", "2.0"}, {"generator", opt.generator}};
  if (!opt.extras.empty()) {
    ojson extras;
    for (const auto& [k, v] : opt.extras) extras[k] = v;
    asset["extras"] = extras;
  }
  gltf["asset"] = asset;
  ojson material{{"name", "wet_skin"},
                 {"pbrMetallicRoughness", {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", opt.roughness}}}};
  if (opt.transmission) {
    material["extensions"]["KHR_materials_transmission"] = {{"transmissionFactor", opt.transmission_factor}};
    gltf["extensionsUsed"] = ojson::array({"KHR_materials_transmission"});
  }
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
      meshes.push_back(add_mesh(w, item.meshes[m], name, mpu));
      const int node = static_cast<int>(nodes.size());
      ojson nj{{"name", name}, {"mesh", static_cast<int>(meshes.size() - 1)}};
      if (item.meshes.size() > 1) {
        Channel s{node, "scale", {}, 3, true};
        for (std::size_t f = 0; f < frames; ++f) {
          const float v = item.frame_mesh[f] == m ? 1.0f : 0.0f;
          s.values.insert(s.values.end(), {v, v, v});
        }
        if (s.values[0] == 0.0f) nj["scale"] = {0.0, 0.0, 0.0};
        channels.push_back(std::move(s));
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
    const int input = anim_accessor(w, times, "SCALAR", 1, true);
    ojson samplers = ojson::array(), chans = ojson::array();
    for (const Channel& c : channels) {
      std::vector<float> out(c.values.begin() + std::ptrdiff_t(clip.first * std::size_t(c.width)),
                             c.values.begin() + std::ptrdiff_t((clip.last + 1) * std::size_t(c.width)));
      const int output = anim_accessor(w, out, c.width == 4 ? "VEC4" : "VEC3", c.width, false);
      samplers.push_back({{"input", input}, {"output", output}, {"interpolation", c.step ? "STEP" : "LINEAR"}});
      chans.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", c.node}, {"path", c.path}}}});
    }
    animations.push_back({{"name", clip.name}, {"samplers", samplers}, {"channels", chans}});
  }

  while (w.bin.size() % 4 != 0) w.bin.push_back(0);
  gltf["scene"] = 0;
  gltf["scenes"] = ojson::array({ojson{{"name", "reef"}, {"nodes", roots}}});
  gltf["nodes"] = nodes;
  gltf["meshes"] = meshes;
  gltf["materials"] = ojson::array({material});
  if (!animations.empty()) gltf["animations"] = animations;
  gltf["accessors"] = w.accessors;
  gltf["bufferViews"] = w.views;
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
