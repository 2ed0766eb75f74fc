#pragma once
// The modified collision-based phyllotaxis of the paper's section 5.1.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "reef/attr/noise.hpp"
#include "reef/math.hpp"

namespace reef::compiler {

struct PhyllotaxisSettings {
  // Fixed mode: organs per cycle, innermost first, each cycle filled to its count.
  // Emergent mode (`emergent`): rings fill from the outside in until no more organs fit
  // on them ("the addition of primordia continues until there is no more room"), and
  // `cycles` is ignored; `radii` then holds the collision radius of each ring from the
  // outside in, its last entry repeated for any further ring.
  std::vector<int> cycles;
  std::vector<double> radii;          // collision radius of an organ in each cycle
  bool emergent = false;
  double divergence_degrees = 137.5;  // angle between successive organs
  double start_radius = 1.0;          // D: the outermost ring, where placement starts
  double min_radius = 0.0;            // no organ nearer the centre (the tentacle-free area)
  double epsilon = 0.01;              // inward step after the first diameter step still collides
  double search_step_degrees = 0.5;   // resolution of the search along the current ring
  double spacing = 1.0;               // two organs collide nearer than spacing * (r_i + r_j)
  // Coherent position noise (gradient noise over the disk): the largest ring offset and
  // the largest azimuth offset, in collision radii, of the outermost cycle; the innermost
  // gets `inner_share` of it, the cycles between in proportion.
  double irregularity = 0.0;
  double inner_share = 0.25;
  double noise_scale = 0.6;           // feature size of the position noise, in the disk's units
  std::uint64_t seed = 0;
};

struct Placement {
  int cycle = 0;            // 0 is the innermost cycle
  int sequence = 0;         // n: the organ's place in the order of addition
  double ring_radius = 0;   // r of the ring it sits on, moved by the position noise
  double angle_degrees = 0;  // its phyllotactic azimuth in [0, 360)
  double noisy_degrees = 0;  // the azimuth it sits at, moved by the position noise
  double spiral_degrees = 0;  // n * divergence, where it would sit without collisions
  bool moved = false;       // a collision moved it along the ring or inward
  double radius = 0;        // its collision radius
  double x = 0, z = 0;      // position in the disk plane
};

struct PhyllotaxisResult {
  std::vector<Placement> placements;  // in order of addition (outermost cycle first)
  std::vector<int> counts;            // organs per cycle, innermost first (as placed)
  std::string error;                  // why it could not place them all, if it could not
};

PhyllotaxisResult place_phyllotaxis(const PhyllotaxisSettings& settings);

// Gradient noise stretched to about [-1, 1] (clamped): the coherent variation of the crown.
double unit_noise(const GradientNoise& noise, vec3 p);

// The exact golden angle, 180 (3 - sqrt 5) degrees.
inline constexpr double kGoldenAngleDegrees = 137.50776405003785;

}  // namespace reef::compiler
