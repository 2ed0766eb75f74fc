#pragma once
// The modified collision-based phyllotaxis of the paper's sections 2.3 and 5.1, on a
// surface of revolution about the y axis: the one placement the anemone's crown and the
// `phyllotaxis` pattern node both use.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "reef/attr/noise.hpp"
#include "reef/math.hpp"

namespace reef::compiler {

// The generating curve of a surface of revolution, in the (radius, height) plane, walked
// by a parameter u that grows or shrinks by one per unit of arc length as placement goes on.
class RevolutionCurve {
 public:
  // The plane y = height walked inward: u is the radius itself (the anemone's disk).
  static RevolutionCurve disk(double height = 0.0);
  // A polyline of (radius, height) points, walked from the first: u is the arc length.
  static RevolutionCurve polyline(const std::vector<glm::dvec2>& points);

  bool forward() const { return forward_; }  // u grows as placement goes on
  double length() const;                                // the polyline's; the disk's is unbounded
  glm::dvec2 point(double u) const;                     // (radius, height), clamped to the ends
  glm::dvec2 tangent(double u) const;                   // unit, the way placement goes

 private:
  std::size_t piece(double u) const;
  std::vector<glm::dvec2> points_;  // empty: the disk
  std::vector<double> at_;          // arc length at each point
  double height_ = 0.0;
  bool forward_ = false;
};

struct PhyllotaxisSettings {
  // Fixed mode: organs per cycle, each cycle filled to its count. Emergent mode
  // (`emergent`): rings are added until no more organs fit ("the addition of primordia
  // continues until there is no more room"), each ring until it is full, and the counts
  // emerge; `cycles` is then ignored.
  std::vector<int> cycles;
  bool emergent = false;
  // The anemone lists its cycles innermost first and places the outermost first: placement
  // then runs from the last listed cycle to the first, and emergent rings are numbered from
  // the last placed. Otherwise cycles are placed and numbered in the order listed.
  bool last_listed_first = true;
  // Collision radius of an organ: per listed cycle (fixed), or per ring in the order placed
  // (emergent); the last entry holds for any further cycle.
  std::vector<double> radii;
  RevolutionCurve curve = RevolutionCurve::disk();
  double start = 1.0;                 // u of the first ring (D, the disk's outer ring, for the anemone)
  double end = 0.0;                   // no organ's edge passes it (the tentacle-free centre)
  double divergence_degrees = 137.5;  // angle between successive organs
  double epsilon = 0.01;              // step along the curve after the first diameter step still collides
  double search_step_degrees = 0.5;   // resolution of the search along the current ring
  double spacing = 1.0;               // two organs collide nearer than spacing * (r_i + r_j)
  // Coherent position noise (gradient noise over the surface): the largest offset along
  // the curve and around the axis, in collision radii, of the cycle listed last (the
  // anemone's outermost; emergent: the first ring), the first listed getting
  // `inner_share` of it, the cycles between in proportion.
  double irregularity = 0.0;
  double inner_share = 0.25;
  double noise_scale = 0.6;  // feature size of the position noise, in the curve's units
  std::uint64_t seed = 0;
  std::size_t limit = std::numeric_limits<std::size_t>::max();  // most organs placed
};

struct Placement {
  int cycle = 0;             // listed index (the anemone: 0 is the innermost cycle)
  int sequence = 0;          // n: the organ's place in the order of addition
  double ring_radius = 0;    // distance from the axis, moved by the position noise
  double angle_degrees = 0;  // its phyllotactic azimuth in [0, 360)
  double noisy_degrees = 0;  // the azimuth it sits at, moved by the position noise
  double spiral_degrees = 0;  // n * divergence, where it would sit without collisions
  bool moved = false;        // a collision moved it along the ring or the curve
  double radius = 0;         // its collision radius
  double x = 0, y = 0, z = 0;  // position (y: the curve's height there)
  vec3 normal{0, 1, 0};      // the surface's normal: the curve's tangent turned a quarter clockwise
  vec3 tangent{1, 0, 0};     // the curve's direction there, the way placement goes
};

struct PhyllotaxisResult {
  enum class Failure { none, cycle_short, none_fit, limit, endless };
  std::vector<Placement> placements;  // in order of addition
  std::vector<int> counts;            // organs per cycle, by listed index (as placed)
  Failure failure = Failure::none;
  int short_cycle = 0, missing = 0;   // cycle_short: the listed cycle and how many it lacks
  std::string error;                  // the failure in words, empty when none
};

PhyllotaxisResult place_phyllotaxis(const PhyllotaxisSettings& settings);

// Gradient noise stretched to about [-1, 1] (clamped): the coherent variation of the crown.
double unit_noise(const GradientNoise& noise, vec3 p);

// The exact golden angle, 180 (3 - sqrt 5) degrees.
inline constexpr double kGoldenAngleDegrees = 137.50776405003785;

}  // namespace reef::compiler
