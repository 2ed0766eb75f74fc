#pragma once
// The binary chunk of a glTF and the buffer views and accessors over it, as plain records:
// the static export turns them into tinygltf's, the animated one into JSON, so that both
// lay out a mesh's attributes and indices the same way.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reef/export/gltf.hpp"
#include "reef/mesh/mesh.hpp"

namespace reef::gltf {

constexpr int kByte = 5120, kUByte = 5121, kShort = 5122, kUShort = 5123, kUInt = 5125, kFloat = 5126;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

struct View {
  std::size_t offset = 0, length = 0, stride = 0;  // stride 0: tightly packed
  int target = 0;                                  // 0: none (animation data)
};

struct Accessor {
  int view = 0, component = kFloat;
  int width = 1;  // 1 SCALAR, 3 VEC3, 4 VEC4
  std::size_t count = 0;
  bool normalized = false;
  std::vector<double> min, max;  // empty: not written
};

const char* type_name(int width);

struct Buffer {
  std::vector<unsigned char> bin;  // the bytes not yet flushed (take_bytes)
  std::size_t flushed = 0;         // the bytes before bin's, already taken
  std::vector<View> views;
  std::vector<Accessor> accessors;

  std::size_t size() const { return flushed + bin.size(); }
  // The bytes appended since the last call, for a writer that streams them out.
  std::vector<unsigned char> take_bytes() {
    flushed += bin.size();
    return std::exchange(bin, {});
  }
  // Appends `data` at a 4-byte boundary as a new view of its own; returns the view.
  template <typename T>
  int view(const std::vector<T>& data, int target, std::size_t stride = 0) {
    pad();
    const std::size_t offset = size();
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    bin.insert(bin.end(), bytes, bytes + data.size() * sizeof(T));
    views.push_back({offset, data.size() * sizeof(T), stride, target});
    return static_cast<int>(views.size() - 1);
  }
  int accessor(int view, int component, int width, std::size_t count, bool normalized = false);
  void pad() {
    while (size() % 4 != 0) bin.push_back(0);
  }
};

// KHR_mesh_quantization's dequantisation, the mesh node's transform: a position is
// translation + scale * its int16 coordinates (one scale for all axes, so normals keep
// their directions).
struct Dequantisation {
  std::array<double, 3> translation{0, 0, 0};
  double scale = 1;
};

struct VertexAttributes {
  int position = -1, normal = -1, colour = -1;  // accessors; colour -1 when the mesh has none
  bool quantised = false;
  Dequantisation dequantisation;  // when quantised
};

// A mesh's positions (metres) and unit normals, as floats or, quantised, as int16
// positions and int8 normalised normals (each padded to 4 bytes per vertex, as vertex
// attributes must be); sRGB colours as linear normalised bytes.
VertexAttributes add_vertex_attributes(Buffer& buffer, const Mesh& mesh, double metres_per_unit, bool quantise);

// The index accessor of the given triangles (all when null): 16-bit below 65535 vertices
// (65535 is the primitive restart value), else 32-bit.
int add_indices(Buffer& buffer, const Mesh& mesh, const std::vector<std::uint32_t>* triangles = nullptr);

// A glTF material as written (metres, linear colour): unset extensions are not written.
struct MaterialRecord {
  std::string name;
  double roughness = 0.45;
  std::optional<double> transmission;          // KHR_materials_transmission
  std::optional<double> thickness;             // KHR_materials_volume, with the two below
  std::optional<double> attenuation_distance;
  std::optional<std::array<double, 3>> attenuation_colour;
  std::optional<double> ior;                   // KHR_materials_ior, only when not 1.5
  bool operator==(const MaterialRecord&) const = default;
};

// The materials of a whole file, static or animated: 0 is the wet skin, every untagged
// part's; tagged parts add one each, shared between meshes where they are written alike.
class MaterialTable {
 public:
  explicit MaterialTable(const GltfOptions& options);
  // With the wet skin as another file wrote it (for parts assembled into one).
  explicit MaterialTable(const MaterialRecord& skin);
  int index_of(const std::optional<Material>& part);
  // A tagged material as written: the index of an equal one, or a new one.
  int index_of(const MaterialRecord& record);
  const std::vector<MaterialRecord>& records() const { return records_; }
  // The extensions the materials use, in the order first met.
  const std::vector<std::string>& extensions() const { return extensions_; }

 private:
  void use(const std::string& extension);
  double metres_per_unit_ = 0.01, roughness_ = 0.45;
  std::vector<MaterialRecord> records_;
  std::vector<std::string> extensions_;
};

}  // namespace reef::gltf
