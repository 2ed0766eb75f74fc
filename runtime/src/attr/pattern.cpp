#include "reef/attr/pattern.hpp"

#include <array>
#include <cmath>

#include "reef/attr/noise.hpp"

namespace reef {

namespace {
double smooth_step(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

Colour colour_of(const Bands& bands, double t) {
  Colour c = bands.base;
  for (const Bands::Band& band : bands.bands) {
    const double d = std::abs(t - band.centre);
    // Soft edges over a fifth of the half width, so the rings are not aliased.
    const double edge = 0.2 * band.half_width;
    const double w = 1.0 - smooth_step(band.half_width - edge, band.half_width + edge, d);
    c = mix(c, band.colour, w);
  }
  return c;
}

Colour colour_of(const Mottle& m, vec3 p) {
  // A noise per seed, built here so Pattern stays a plain value. A creature's parts blend
  // patterns of a few seeds at every vertex: a table per seed, a few kept per thread, not
  // one rebuilt each time the seed changes.
  struct SeededNoise {
    std::uint64_t seed = ~0ULL;
    GradientNoise noise{0};
  };
  thread_local std::array<SeededNoise, 8> kept;
  thread_local std::size_t next = 0;
  const GradientNoise* noise = nullptr;
  for (const SeededNoise& k : kept)
    if (k.seed == m.seed) noise = &k.noise;
  if (!noise) {
    SeededNoise& k = kept[next++ % kept.size()];
    k = {m.seed, GradientNoise(m.seed)};
    noise = &k.noise;
  }
  const double n = noise->fractal(p * m.frequency, 3);
  const double blotch = smooth_step(m.threshold - 0.02, m.threshold + 0.02, n);
  Colour c = mix(m.base, m.blotch, blotch);
  if (m.outline_width > 0.0) {
    const double d = std::abs(n - m.threshold);
    const double rim = 1.0 - smooth_step(0.5 * m.outline_width, m.outline_width, d);
    c = mix(c, m.outline, rim);
  }
  return c;
}
}  // namespace

Colour pattern_colour(const Pattern& pattern, vec3 p, double axis_t) {
  if (const auto* b = std::get_if<Bands>(&pattern)) return colour_of(*b, axis_t);
  return colour_of(std::get<Mottle>(pattern), p);
}

}  // namespace reef
