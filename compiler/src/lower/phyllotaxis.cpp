#include "reef/compiler/lower/phyllotaxis.hpp"

#include <algorithm>
#include <cmath>

#include "reef/attr/noise.hpp"
#include "reef/attr/random.hpp"

namespace reef::compiler {

namespace {
bool collides(const std::vector<Placement>& placed, double x, double z, double radius, double spacing) {
  for (const Placement& p : placed) {
    const double dx = p.x - x, dz = p.z - z, reach = spacing * (p.radius + radius);
    if (dx * dx + dz * dz < reach * reach) return true;
  }
  return false;
}
}  // namespace

double unit_noise(const GradientNoise& noise, vec3 p) {
  // Gradient noise spreads about +-0.45 at most points: stretched to about +-1, clamped.
  return std::clamp(2.2 * noise.at(p), -1.0, 1.0);
}

PhyllotaxisResult place_phyllotaxis(const PhyllotaxisSettings& s) {
  PhyllotaxisResult out;
  // Two coherent fields over the disk, one for the ring offset and one for the azimuth.
  const GradientNoise ring_noise(mix_seed(s.seed, 0x9417)), turn_noise(mix_seed(s.seed, 0x9418));
  const double freq = 1.0 / std::max(1e-6, s.noise_scale);
  const int fixed_cycles = static_cast<int>(s.cycles.size());
  auto radius_of_ring = [&](int ring) {  // emergent: rings from the outside in
    return s.radii.empty() ? 0.1 : s.radii[std::min<std::size_t>(ring, s.radii.size() - 1)];
  };
  // Emergent rings get the irregularity of the fixed mode's four cycles, outermost first.
  auto weight_of = [&](int cycle_or_ring) {
    if (s.emergent) return std::max(0.0, 1.0 - cycle_or_ring / 3.0);
    return fixed_cycles > 1 ? double(cycle_or_ring) / (fixed_cycles - 1) : 1.0;
  };
  double r = s.start_radius;
  int n = 0;
  std::vector<int> per_ring;  // outermost first
  // Layers fill from the outermost cycle inward (section 5.1: theta_0 = 0, r_0 = D).
  const int layers = s.emergent ? 1 << 20 : fixed_cycles;
  for (int layer = 0; layer < layers; ++layer) {
    const int cycle = s.emergent ? layer : fixed_cycles - 1 - layer;
    const double radius = s.emergent ? radius_of_ring(layer) : s.radii[cycle];
    if (s.emergent && r - radius < s.min_radius) break;  // no room for another ring
    // Outer cycles carry more of the irregularity than inner ones.
    const double w = weight_of(cycle);
    const double amp = s.irregularity * (s.inner_share + (1 - s.inner_share) * w) * radius;
    int placed = 0;
    bool stepped = false;
    const double cycle_ring = r;
    const int wanted = s.emergent ? 1 << 20 : s.cycles[cycle];
    while (placed < wanted) {
      if (r - radius < s.min_radius) {
        if (s.emergent) break;
        out.error = "the tentacles do not fit on the disk: cycle " + std::to_string(cycle + 1) + " still needs " +
                    std::to_string(s.cycles[cycle] - placed) + " more";
        return out;
      }
      // theta_n = n * alpha, computed afresh each time: never accumulated.
      const double spiral = std::fmod(n * s.divergence_degrees, 360.0);
      // A place on the ring, moved by the coherent noise at that place.
      auto at = [&](double deg, double& ring, double& x, double& z, double& azimuth) {
        const double a = deg * kPi / 180.0;
        const vec3 q{r * std::cos(a) * freq, r * std::sin(a) * freq, 0.37 + 1.3 * cycle};
        ring = r + amp * unit_noise(ring_noise, q);
        azimuth = deg + (amp / std::max(r, 1e-9)) * unit_noise(turn_noise, q) * 180.0 / kPi;
        azimuth = std::fmod(azimuth + 360.0, 360.0);
        const double b = azimuth * kPi / 180.0;
        x = ring * std::cos(b);
        z = ring * std::sin(b);
      };
      double ring = 0, x = 0, z = 0, angle = spiral, noisy = 0;
      at(spiral, ring, x, z, noisy);
      bool moved = false;
      if (collides(out.placements, x, z, radius, s.spacing)) {
        // Search the rest of the current ring for a free place.
        bool found = false;
        for (double step = s.search_step_degrees; step < 360.0; step += s.search_step_degrees) {
          double cr = 0, cx = 0, cz = 0, ca = 0;
          const double a = std::fmod(spiral + step, 360.0);
          at(a, cr, cx, cz, ca);
          if (!collides(out.placements, cx, cz, radius, s.spacing)) {
            ring = cr, x = cx, z = cz, angle = a, noisy = ca;
            found = true;
            break;
          }
        }
        if (!found) {
          // Emergent: the ring is full, the next cycle begins further in.
          if (s.emergent) break;
          // Fixed: step in by a tentacle diameter, then by epsilon, and retry.
          r -= stepped ? s.epsilon : s.spacing * 2 * radius;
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
      p.noisy_degrees = noisy;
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
    if (s.emergent && placed == 0) break;
    per_ring.push_back(placed);
    // The next cycle starts one spaced diameter inside this cycle's first ring: where
    // organs this cycle could not fit there already sit, the collisions move it on.
    const double next = s.emergent ? radius_of_ring(layer + 1) : (cycle > 0 ? s.radii[cycle - 1] : radius);
    r = cycle_ring - s.spacing * (radius + next);
  }
  out.counts.assign(per_ring.rbegin(), per_ring.rend());
  if (s.emergent) {
    // Cycles are numbered innermost first, as in the fixed mode.
    const int rings = static_cast<int>(per_ring.size());
    for (Placement& p : out.placements) p.cycle = rings - 1 - p.cycle;
    if (out.placements.empty()) out.error = "not one tentacle fits on the disk";
  }
  return out;
}

}  // namespace reef::compiler
