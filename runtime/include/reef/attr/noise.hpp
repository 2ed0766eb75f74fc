#pragma once
// Seeded 3D gradient noise (Perlin's improved noise with a seeded permutation).
#include <array>
#include <cstdint>

#include "reef/math.hpp"

namespace reef {

class GradientNoise {
 public:
  explicit GradientNoise(std::uint64_t seed);
  // In about [-1, 1], 0 at lattice points, C2 between them.
  double at(vec3 p) const;
  // Sum of `octaves` octaves, each at twice the frequency and half the amplitude.
  double fractal(vec3 p, int octaves) const;

 private:
  std::array<std::uint8_t, 512> perm_{};
};

}  // namespace reef
