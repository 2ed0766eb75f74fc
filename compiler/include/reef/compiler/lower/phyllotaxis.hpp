#pragma once
// The modified collision-based phyllotaxis of the paper's section 5.1.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "reef/math.hpp"

namespace reef::compiler {

struct PhyllotaxisSettings {
  std::vector<int> cycles;            // organs per cycle, innermost first
  std::vector<double> radii;          // collision radius of an organ in each cycle
  double divergence_degrees = 137.5;  // angle between successive organs
  double start_radius = 1.0;          // D: the outermost ring, where placement starts
  double min_radius = 0.0;            // no organ nearer the centre (the tentacle-free area)
  double epsilon = 0.01;              // inward step after the first diameter step still collides
  double search_step_degrees = 0.5;   // resolution of the search along the current ring
  double irregularity = 0.0;          // relative jitter of ring radius, more for outer cycles
  std::uint64_t seed = 0;
};

struct Placement {
  int cycle = 0;            // 0 is the innermost cycle
  int sequence = 0;         // n: the organ's place in the order of addition
  double ring_radius = 0;   // r of the ring it sits on
  double angle_degrees = 0;  // its azimuth in [0, 360)
  double spiral_degrees = 0;  // n * divergence, where it would sit without collisions
  bool moved = false;       // a collision moved it along the ring or inward
  double radius = 0;        // its collision radius
  double x = 0, z = 0;      // position in the disk plane
};

struct PhyllotaxisResult {
  std::vector<Placement> placements;  // in order of addition (outermost cycle first)
  std::string error;                  // why it could not place them all, if it could not
};

PhyllotaxisResult place_phyllotaxis(const PhyllotaxisSettings& settings);

// The exact golden angle, 180 (3 - sqrt 5) degrees.
inline constexpr double kGoldenAngleDegrees = 137.50776405003785;

}  // namespace reef::compiler
