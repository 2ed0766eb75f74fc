#include "reef/attr/noise.hpp"

#include <cmath>

#include "reef/attr/random.hpp"

namespace reef {

GradientNoise::GradientNoise(std::uint64_t seed) {
  std::array<std::uint8_t, 256> p{};
  for (int i = 0; i < 256; ++i) p[i] = static_cast<std::uint8_t>(i);
  Pcg32 rng(seed, 0x4015e);
  for (std::uint32_t i = 255; i > 0; --i) std::swap(p[i], p[rng.below(i + 1)]);
  for (int i = 0; i < 512; ++i) perm_[i] = p[i & 255];
}

namespace {
double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
double lerp(double t, double a, double b) { return a + t * (b - a); }
double grad(int hash, double x, double y, double z) {
  const int h = hash & 15;
  const double u = h < 8 ? x : y;
  const double v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
  return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}
}  // namespace

double GradientNoise::at(vec3 p) const {
  const double fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
  const int X = static_cast<int>(fx) & 255, Y = static_cast<int>(fy) & 255, Z = static_cast<int>(fz) & 255;
  const double x = p.x - fx, y = p.y - fy, z = p.z - fz;
  const double u = fade(x), v = fade(y), w = fade(z);
  const int A = perm_[X] + Y, AA = perm_[A] + Z, AB = perm_[A + 1] + Z;
  const int B = perm_[X + 1] + Y, BA = perm_[B] + Z, BB = perm_[B + 1] + Z;
  return lerp(w,
              lerp(v, lerp(u, grad(perm_[AA], x, y, z), grad(perm_[BA], x - 1, y, z)),
                   lerp(u, grad(perm_[AB], x, y - 1, z), grad(perm_[BB], x - 1, y - 1, z))),
              lerp(v, lerp(u, grad(perm_[AA + 1], x, y, z - 1), grad(perm_[BA + 1], x - 1, y, z - 1)),
                   lerp(u, grad(perm_[AB + 1], x, y - 1, z - 1), grad(perm_[BB + 1], x - 1, y - 1, z - 1))));
}

double GradientNoise::fractal(vec3 p, int octaves) const {
  double sum = 0.0, amp = 1.0, norm = 0.0;
  for (int i = 0; i < octaves; ++i) {
    sum += amp * at(p);
    norm += amp;
    p *= 2.0;
    amp *= 0.5;
  }
  return norm > 0.0 ? sum / norm : 0.0;
}

}  // namespace reef
