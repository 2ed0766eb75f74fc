#include "reef/compiler/lower/phyllotaxis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "reef/attr/random.hpp"

namespace reef::compiler {

namespace {

// The organs placed so far, binned in cells wider than the widest collision, so that a
// test looks at the neighbouring cells only.
class Placed {
 public:
  explicit Placed(double cell) : cell_(cell) {}
  const std::vector<Placement>& all() const { return all_; }
  std::vector<Placement>& all() { return all_; }
  bool collides(vec3 p, double radius, double spacing) const {
    const auto k = key(p);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == cells_.end()) continue;
          for (std::size_t j : it->second) {
            const Placement& q = all_[j];
            const double ex = q.x - p.x, ey = q.y - p.y, ez = q.z - p.z, reach = spacing * (q.radius + radius);
            if (ex * ex + ey * ey + ez * ez < reach * reach) return true;
          }
        }
    return false;
  }
  void add(const Placement& p) {
    cells_[key({p.x, p.y, p.z})].push_back(all_.size());
    all_.push_back(p);
  }

 private:
  std::array<long, 3> key(vec3 p) const {
    return {std::lround(std::floor(p.x / cell_)), std::lround(std::floor(p.y / cell_)), std::lround(std::floor(p.z / cell_))};
  }
  double cell_;
  std::vector<Placement> all_;
  std::map<std::array<long, 3>, std::vector<std::size_t>> cells_;
};

// Where an organ goes on the current ring at a phyllotactic azimuth: moved along the curve
// and around the axis by the coherent noise at that place.
struct Candidate {
  Placement p;
  double angle = 0;
};

}  // namespace

RevolutionCurve RevolutionCurve::disk(double height) {
  RevolutionCurve c;
  c.height_ = height;
  return c;
}

RevolutionCurve RevolutionCurve::polyline(const std::vector<glm::dvec2>& points) {
  RevolutionCurve c;
  c.forward_ = true;
  for (const glm::dvec2& q : points) {
    if (!c.points_.empty() && glm::length(q - c.points_.back()) == 0.0) continue;
    c.at_.push_back(c.points_.empty() ? 0.0 : c.at_.back() + glm::length(q - c.points_.back()));
    c.points_.push_back(q);
  }
  return c;
}

double RevolutionCurve::length() const {
  if (!forward_) return std::numeric_limits<double>::infinity();
  return at_.empty() ? 0.0 : at_.back();
}

std::size_t RevolutionCurve::piece(double u) const {
  std::size_t i = 1;
  while (i + 1 < points_.size() && at_[i] < u) ++i;
  return i;
}

glm::dvec2 RevolutionCurve::point(double u) const {
  if (!forward_) return {u, height_};
  if (points_.size() < 2) return points_.empty() ? glm::dvec2(0.0) : points_[0];
  const std::size_t i = piece(u);
  const double len = at_[i] - at_[i - 1];
  const double t = len > 0 ? std::clamp((u - at_[i - 1]) / len, 0.0, 1.0) : 0.0;
  return points_[i - 1] + t * (points_[i] - points_[i - 1]);
}

glm::dvec2 RevolutionCurve::tangent(double u) const {
  if (!forward_) return {-1, 0};
  if (points_.size() < 2) return {1, 0};
  const std::size_t i = piece(u);
  const glm::dvec2 d = points_[i] - points_[i - 1];
  return glm::length(d) > 0 ? d / glm::length(d) : glm::dvec2(1, 0);
}

double unit_noise(const GradientNoise& noise, vec3 p) {
  // Gradient noise spreads about +-0.45 at most points: stretched to about +-1, clamped.
  return std::clamp(2.2 * noise.at(p), -1.0, 1.0);
}

PhyllotaxisResult place_phyllotaxis(const PhyllotaxisSettings& s) {
  using Failure = PhyllotaxisResult::Failure;
  PhyllotaxisResult out;
  auto fail = [&](Failure f, std::string why) {
    out.failure = f;
    out.error = std::move(why);
    return out;
  };
  if (s.radii.empty()) return fail(Failure::none_fit, "no organ size given");
  const RevolutionCurve& curve = s.curve;
  const bool forward = curve.forward(), fill = s.emergent;
  // Two coherent fields over the surface, one for the offset along the curve and one for the azimuth.
  const GradientNoise ring_noise(mix_seed(s.seed, 0x9417)), turn_noise(mix_seed(s.seed, 0x9418));
  const double freq = 1.0 / std::max(1e-6, s.noise_scale);
  const int listed = static_cast<int>(s.cycles.size());
  auto radius_of = [&](int index) { return s.radii[std::min<std::size_t>(index, s.radii.size() - 1)]; };
  // The irregularity's share: the cycle listed last (emergent: the first ring) gets all of it.
  auto weight_of = [&](int index) {
    if (fill) return std::max(0.0, 1.0 - index / 3.0);
    return listed > 1 ? double(index) / (listed - 1) : 1.0;
  };
  auto listed_index = [&](int layer) { return s.last_listed_first ? listed - 1 - layer : layer; };
  auto past_end = [&](double u, double radius) { return forward ? u + radius > s.end : u - radius < s.end; };
  auto advance = [&](double u, double by) { return forward ? u + by : u - by; };
  double widest = 0;
  for (double r : s.radii) widest = std::max(widest, r);
  Placed placed(std::max(1e-9, 1.01 * s.spacing * 2 * widest));
  std::vector<int> per_layer;  // in the order placed
  double u = s.start;
  int n = 0;
  std::size_t steps = 0;  // moves along the curve: tiny organs on a long curve must not run for ever
  const int layers = fill ? std::numeric_limits<int>::max() : listed;
  // Layers fill from the first ring on (section 5.1: theta_0 = 0, r_0 = D).
  for (int layer = 0; layer < layers; ++layer) {
    const int cycle = fill ? layer : listed_index(layer);
    const double radius = radius_of(cycle);
    if (fill && past_end(u, radius)) break;  // no room for another ring
    const double w = weight_of(cycle);
    const double amp = s.irregularity * (s.inner_share + (1 - s.inner_share) * w) * radius;
    int count = 0;
    bool stepped = fill && layer > 0;  // a new ring already moved on by a diameter
    const double cycle_ring = u;
    const int wanted = fill ? std::numeric_limits<int>::max() : s.cycles[cycle];
    while (count < wanted) {
      if (past_end(u, radius)) {
        if (fill) break;
        out.short_cycle = cycle;
        out.missing = s.cycles[cycle] - count;
        return fail(Failure::cycle_short, "cycle " + std::to_string(cycle + 1) + " still needs " +
                                              std::to_string(s.cycles[cycle] - count) + " more");
      }
      if (placed.all().size() >= s.limit)
        return fail(Failure::limit, "more than " + std::to_string(s.limit) + " copies");
      // theta_n = n * alpha, computed afresh each time: never accumulated.
      const double spiral = std::fmod(n * s.divergence_degrees, 360.0);
      const glm::dvec2 on = curve.point(u);
      auto candidate = [&](double deg) {
        Candidate c;
        c.angle = deg;
        const double a = deg * kPi / 180.0;
        const vec3 q{on.x * std::cos(a) * freq, on.x * std::sin(a) * freq, 0.37 + 1.3 * cycle + on.y * freq};
        const double along = u + amp * unit_noise(ring_noise, q);
        double azimuth = deg + (amp / std::max(on.x, 1e-9)) * unit_noise(turn_noise, q) * 180.0 / kPi;
        azimuth = std::fmod(azimuth + 360.0, 360.0);
        const double b = azimuth * kPi / 180.0;
        const glm::dvec2 q2 = curve.point(along), t = curve.tangent(along);
        c.p.ring_radius = q2.x;
        c.p.noisy_degrees = azimuth;
        c.p.x = q2.x * std::cos(b);
        c.p.y = q2.y;
        c.p.z = q2.x * std::sin(b);
        c.p.tangent = {t.x * std::cos(b), t.y, t.x * std::sin(b)};
        c.p.normal = {t.y * std::cos(b), -t.x, t.y * std::sin(b)};
        return c;
      };
      auto free = [&](const Candidate& c) { return !placed.collides({c.p.x, c.p.y, c.p.z}, radius, s.spacing); };
      Candidate c = candidate(spiral);
      bool moved = false;
      if (!free(c)) {
        // Search the rest of the current ring for a free place; a ring narrower than an
        // organ lies inside the organ already there, and has none.
        bool found = false;
        for (double step = s.search_step_degrees; step < 360.0 && on.x >= radius; step += s.search_step_degrees) {
          const Candidate other = candidate(std::fmod(spiral + step, 360.0));
          if (free(other)) {
            c = other;
            found = true;
            break;
          }
        }
        if (!found) {
          // Emergent: the ring is full, the next cycle begins further on.
          if (fill && count > 0) break;
          // Step on along the curve by an organ's spaced diameter, then by epsilon, and retry.
          u = advance(u, stepped ? s.epsilon : s.spacing * 2 * radius);
          stepped = true;
          if (++steps > 1000000) return fail(Failure::endless, "a million steps along the curve did not end the placement");
          continue;
        }
        moved = true;
      }
      Placement& p = c.p;
      p.cycle = cycle;
      p.sequence = n;
      p.angle_degrees = c.angle;
      p.spiral_degrees = spiral;
      p.moved = moved;
      p.radius = radius;
      placed.add(p);
      stepped = false;
      ++count;
      ++n;
    }
    if (fill && count == 0) break;
    per_layer.push_back(count);
    // The next cycle starts one spaced diameter on from this cycle's first ring: where
    // organs this cycle could not fit there already sit, the collisions move it on.
    const double next = fill ? radius_of(layer + 1) : (layer + 1 < listed ? radius_of(listed_index(layer + 1)) : radius);
    u = advance(cycle_ring, s.spacing * (radius + next));
  }
  out.placements = std::move(placed.all());
  if (s.last_listed_first) out.counts.assign(per_layer.rbegin(), per_layer.rend());
  else out.counts = per_layer;
  if (fill) {
    // Emergent rings numbered like the listed cycles: from the last placed when the last listed goes first.
    const int rings = static_cast<int>(per_layer.size());
    if (s.last_listed_first)
      for (Placement& p : out.placements) p.cycle = rings - 1 - p.cycle;
    if (out.placements.empty()) return fail(Failure::none_fit, "not one fits");
  }
  return out;
}

}  // namespace reef::compiler
