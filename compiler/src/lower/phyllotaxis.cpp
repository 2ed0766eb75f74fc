#include "reef/compiler/lower/phyllotaxis.hpp"

#include <cmath>

#include "reef/attr/random.hpp"

namespace reef::compiler {

namespace {
bool collides(const std::vector<Placement>& placed, double x, double z, double radius) {
  for (const Placement& p : placed) {
    const double dx = p.x - x, dz = p.z - z;
    if (dx * dx + dz * dz < (p.radius + radius) * (p.radius + radius)) return true;
  }
  return false;
}
}  // namespace

PhyllotaxisResult place_phyllotaxis(const PhyllotaxisSettings& s) {
  PhyllotaxisResult out;
  Pcg32 rng(s.seed, 0x9417);
  const int cycles = static_cast<int>(s.cycles.size());
  double r = s.start_radius;
  int n = 0;
  // Layers fill from the outermost cycle inward (section 5.1: theta_0 = 0, r_0 = D).
  for (int cycle = cycles - 1; cycle >= 0; --cycle) {
    const double radius = s.radii[cycle];
    // Outer cycles carry more of the irregularity than inner ones.
    const double weight = cycles > 1 ? double(cycle) / (cycles - 1) : 1.0;
    const double jitter = s.irregularity * (0.35 + 0.65 * weight) * radius;
    int placed = 0;
    bool stepped = false;
    while (placed < s.cycles[cycle]) {
      if (r - radius < s.min_radius) {
        out.error = "the tentacles do not fit on the disk: cycle " + std::to_string(cycle + 1) + " still needs " +
                    std::to_string(s.cycles[cycle] - placed) + " more";
        return out;
      }
      // theta_n = n * alpha, computed afresh each time: never accumulated.
      const double spiral = std::fmod(n * s.divergence_degrees, 360.0);
      const double ring = r + jitter * (rng.uniform() - 0.5);
      auto at = [&](double deg) {
        const double a = deg * kPi / 180.0;
        return std::pair{ring * std::cos(a), ring * std::sin(a)};
      };
      double angle = spiral;
      auto [x, z] = at(angle);
      bool moved = false;
      if (collides(out.placements, x, z, radius)) {
        // Search the rest of the current ring for a free place.
        bool found = false;
        for (double step = s.search_step_degrees; step < 360.0; step += s.search_step_degrees) {
          const double a = std::fmod(spiral + step, 360.0);
          const auto [cx, cz] = at(a);
          if (!collides(out.placements, cx, cz, radius)) {
            angle = a;
            x = cx;
            z = cz;
            found = true;
            break;
          }
        }
        if (!found) {
          // The ring is full: step in by a tentacle diameter, then by epsilon, and retry.
          r -= stepped ? s.epsilon : 2 * radius;
          stepped = true;
          continue;
        }
        moved = true;
      }
      Placement p;
      p.cycle = cycle;
      p.sequence = n;
      p.ring_radius = ring;
      p.angle_degrees = angle;
      p.spiral_degrees = spiral;
      p.moved = moved;
      p.radius = radius;
      p.x = x;
      p.z = z;
      out.placements.push_back(p);
      stepped = false;
      ++placed;
      ++n;
    }
    // The next cycle starts one diameter further in.
    if (cycle > 0) r -= radius + s.radii[cycle - 1];
  }
  return out;
}

}  // namespace reef::compiler
