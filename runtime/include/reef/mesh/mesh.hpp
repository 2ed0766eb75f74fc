#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "reef/attr/colour.hpp"
#include "reef/attr/material.hpp"
#include "reef/math.hpp"

namespace reef {

// A triangle mesh in model units; faces wind counter-clockwise seen from outside.
struct Mesh {
  std::vector<vec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<vec3> normals;     // unit, outward, from the field gradient
  std::vector<Colour> colours;   // sRGB, from the tree's attributes
  // Parts with their own materials, over the one vertex array: triangle i belongs to part
  // triangle_parts[i], whose material is parts[k] (nullopt: untagged, the export's own
  // material). Both empty when the tree has no material tags: one untagged part.
  std::vector<std::optional<Material>> parts;
  std::vector<std::uint32_t> triangle_parts;
  Box bounds() const {
    Box b;
    for (const vec3& p : positions) b.expand(p);
    return b;
  }
};

}  // namespace reef
