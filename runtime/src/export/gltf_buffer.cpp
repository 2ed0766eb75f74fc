#include "gltf_buffer.hpp"

#include <algorithm>
#include <cmath>

#include "reef/attr/colour.hpp"

namespace reef::gltf {

namespace {

std::uint8_t to_byte(double linear) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(linear, 0.0, 1.0) * 255.0));
}

// Normalised in float so that a written float normal is unit to float precision.
glm::vec3 unit_normal(const Mesh& mesh, std::size_t i) {
  glm::vec3 nv = i < mesh.normals.size() ? glm::vec3(mesh.normals[i]) : glm::vec3(0, 1, 0);
  return glm::length(nv) > 0 ? glm::normalize(nv) : glm::vec3(0, 1, 0);
}

void add_float_attributes(Buffer& b, const Mesh& mesh, double mpu, VertexAttributes& out) {
  const std::size_t n = mesh.positions.size();
  std::vector<float> pos(3 * n), nor(3 * n);
  std::vector<double> lo(3, INFINITY), hi(3, -INFINITY);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 nv = unit_normal(mesh, i);
    for (int k = 0; k < 3; ++k) {
      const float v = static_cast<float>(mesh.positions[i][k] * mpu);
      pos[3 * i + std::size_t(k)] = v;
      lo[std::size_t(k)] = std::min(lo[std::size_t(k)], double(v));
      hi[std::size_t(k)] = std::max(hi[std::size_t(k)], double(v));
      nor[3 * i + std::size_t(k)] = nv[k];
    }
  }
  out.position = b.accessor(b.view(pos, kArrayBuffer), kFloat, 3, n);
  b.accessors[std::size_t(out.position)].min = lo;
  b.accessors[std::size_t(out.position)].max = hi;
  out.normal = b.accessor(b.view(nor, kArrayBuffer), kFloat, 3, n);
}

// One grid over the mesh's box, as fine as int16 allows along its longest side.
void add_quantised_attributes(Buffer& b, const Mesh& mesh, double mpu, VertexAttributes& out) {
  const std::size_t n = mesh.positions.size();
  const Box box = mesh.bounds();
  const vec3 lo = box.lo * mpu, hi = box.hi * mpu, centre = 0.5 * (lo + hi);
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 0.0});
  const double scale = extent > 0 ? extent / 65534.0 : 1.0;
  std::vector<std::int16_t> pos(4 * n, 0);
  std::vector<std::int8_t> nor(4 * n, 0);
  std::vector<double> qlo(3, INFINITY), qhi(3, -INFINITY);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 nv = unit_normal(mesh, i);
    for (int k = 0; k < 3; ++k) {
      const double q = std::clamp(std::round((mesh.positions[i][k] * mpu - centre[k]) / scale), -32767.0, 32767.0);
      pos[4 * i + std::size_t(k)] = static_cast<std::int16_t>(q);
      qlo[std::size_t(k)] = std::min(qlo[std::size_t(k)], q);
      qhi[std::size_t(k)] = std::max(qhi[std::size_t(k)], q);
      nor[4 * i + std::size_t(k)] = static_cast<std::int8_t>(std::lround(std::clamp(nv[k], -1.0f, 1.0f) * 127.0f));
    }
  }
  out.position = b.accessor(b.view(pos, kArrayBuffer, 8), kShort, 3, n);
  b.accessors[std::size_t(out.position)].min = qlo;
  b.accessors[std::size_t(out.position)].max = qhi;
  out.normal = b.accessor(b.view(nor, kArrayBuffer, 4), kByte, 3, n, true);
  out.quantised = true;
  out.dequantisation = {{centre.x, centre.y, centre.z}, scale};
}

}  // namespace

const char* type_name(int width) { return width == 1 ? "SCALAR" : width == 3 ? "VEC3" : width == 4 ? "VEC4" : "VEC2"; }

int Buffer::accessor(int view, int component, int width, std::size_t count, bool normalized) {
  accessors.push_back({view, component, width, count, normalized, {}, {}});
  return static_cast<int>(accessors.size() - 1);
}

VertexAttributes add_vertex_attributes(Buffer& b, const Mesh& mesh, double mpu, bool quantise) {
  VertexAttributes out;
  if (quantise) add_quantised_attributes(b, mesh, mpu, out);
  else add_float_attributes(b, mesh, mpu, out);
  const std::size_t n = mesh.positions.size();
  if (mesh.colours.size() == n) {
    std::vector<std::uint8_t> col(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const Colour& c = mesh.colours[i];
      col[4 * i + 0] = to_byte(srgb_to_linear(c.r));
      col[4 * i + 1] = to_byte(srgb_to_linear(c.g));
      col[4 * i + 2] = to_byte(srgb_to_linear(c.b));
      col[4 * i + 3] = 255;
    }
    out.colour = b.accessor(b.view(col, kArrayBuffer), kUByte, 4, n, true);
  }
  return out;
}

namespace {
template <typename Index>
int add_indices_as(Buffer& b, const Mesh& mesh, const std::vector<std::uint32_t>* triangles, int component) {
  std::vector<Index> idx;
  idx.reserve((triangles ? triangles->size() : mesh.triangles.size()) * 3);
  auto put = [&](const std::array<std::uint32_t, 3>& t) {
    for (std::uint32_t v : t) idx.push_back(static_cast<Index>(v));
  };
  if (triangles)
    for (std::uint32_t t : *triangles) put(mesh.triangles[t]);
  else
    for (const auto& t : mesh.triangles) put(t);
  return b.accessor(b.view(idx, kElementArrayBuffer), component, 1, idx.size());
}
}  // namespace

int add_indices(Buffer& b, const Mesh& mesh, const std::vector<std::uint32_t>* triangles) {
  if (mesh.positions.size() < 65535) return add_indices_as<std::uint16_t>(b, mesh, triangles, kUShort);
  return add_indices_as<std::uint32_t>(b, mesh, triangles, kUInt);
}

MaterialTable::MaterialTable(const GltfOptions& options)
    : metres_per_unit_(options.metres_per_unit), roughness_(options.roughness) {
  MaterialRecord skin;
  skin.name = "wet_skin";
  skin.roughness = options.roughness;
  if (options.transmission) {
    skin.transmission = options.transmission_factor;
    use("KHR_materials_transmission");
  }
  records_.push_back(skin);
}

MaterialTable::MaterialTable(const MaterialRecord& skin) {
  if (skin.transmission) use("KHR_materials_transmission");
  records_.push_back(skin);
}

void MaterialTable::use(const std::string& extension) {
  if (std::find(extensions_.begin(), extensions_.end(), extension) == extensions_.end()) extensions_.push_back(extension);
}

// A tagged part's material: the wet skin's PBR base with the part's own transmission,
// volume and index of refraction. The extensions are used, never required: a viewer
// without them draws the base colour, opaque.
int MaterialTable::index_of(const std::optional<Material>& part) {
  if (!part) return 0;
  const Material& m = *part;
  const double mpu = metres_per_unit_;
  MaterialRecord r;
  r.name = m.name;
  r.roughness = m.roughness.value_or(roughness_);
  if (m.translucent()) {
    r.transmission = m.transmission;
    if (m.thickness > 0) {
      r.thickness = m.thickness * mpu;
      if (m.attenuation_distance) r.attenuation_distance = *m.attenuation_distance * mpu;
      if (m.attenuation_colour) {
        const Colour& c = *m.attenuation_colour;
        r.attenuation_colour = std::array<double, 3>{srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
      }
    }
  }
  if (m.ior != 1.5) r.ior = m.ior;
  return index_of(r);
}

// Equal records are one material (the skin, 0, is never a tagged part's), so that parts
// assembled from other files find the same table.
int MaterialTable::index_of(const MaterialRecord& r) {
  for (std::size_t i = 1; i < records_.size(); ++i)
    if (records_[i] == r) return static_cast<int>(i);
  if (r.transmission) use("KHR_materials_transmission");
  if (r.thickness) use("KHR_materials_volume");
  if (r.ior) use("KHR_materials_ior");
  records_.push_back(r);
  return static_cast<int>(records_.size() - 1);
}

}  // namespace reef::gltf
