#pragma once
// Procedural surface colour on a primitive, evaluated in the primitive's own space so
// that it follows every warp above it.
#include <cstdint>
#include <variant>
#include <vector>

#include "reef/attr/colour.hpp"
#include "reef/math.hpp"

namespace reef {

// Rings across a segment or cone, at parameter t along its axis (0 at a, 1 at b).
struct Bands {
  struct Band {
    double centre = 0.5;      // t of the band's middle
    double half_width = 0.05;  // in t
    Colour colour;
  };
  Colour base;
  std::vector<Band> bands;
};

// Noise blotches over a base colour, optionally outlined (the leather star's grey rims).
struct Mottle {
  Colour base;
  Colour blotch;
  Colour outline;
  double frequency = 1.0;      // noise lattice cells per model unit
  double threshold = 0.1;      // noise above it is blotch
  double outline_width = 0.0;  // in noise units; 0 draws no outline
  std::uint64_t seed = 0;
};

using Pattern = std::variant<Bands, Mottle>;

// Colour of a pattern at local point p; axis_t is the point's t along the primitive's
// axis (used by bands).
Colour pattern_colour(const Pattern& pattern, vec3 p, double axis_t);

}  // namespace reef
