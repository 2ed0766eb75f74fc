#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "reef/attr/colour.hpp"
#include "reef/math.hpp"

namespace reef {

// A triangle mesh in model units; faces wind counter-clockwise seen from outside.
struct Mesh {
  std::vector<vec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<vec3> normals;     // unit, outward, from the field gradient
  std::vector<Colour> colours;   // sRGB, from the tree's attributes
  Box bounds() const {
    Box b;
    for (const vec3& p : positions) b.expand(p);
    return b;
  }
};

}  // namespace reef
