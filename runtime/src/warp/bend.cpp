#include "reef/warp/bend.hpp"

#include <cmath>
#include <array>
#include <vector>
#include "reef/format.hpp"

namespace reef {


vec3 to_world(const Bend& w, vec3 p) {
  if (w.rate == 0.0) return p;
  const double k = w.rate;
  const double yh = std::clamp(p.y, w.range_min, w.range_max);
  const double theta = k * (yh - w.centre);
  const double c = std::cos(theta), s = std::sin(theta);
  const double d = p.y - yh;
  return {p.x, -s * (p.z - 1.0 / k) + w.centre + c * d, c * (p.z - 1.0 / k) + 1.0 / k + s * d};
}

WarpedPoint to_rest(const Bend& w, vec3 p) {
  const vec3 rest = unbend(w, p);
  return {rest, inverse_jacobian(w, rest)};
}

mat3 inverse_jacobian(const Bend& w, vec3 rest) {
  if (w.rate == 0.0) return mat3(1.0);
  // The forward Jacobian is [[1,0,0],[0,C a,-S],[0,S a,C]] with det a: invert it in closed form.
  const double yh = std::clamp(rest.y, w.range_min, w.range_max);
  const double theta = w.rate * (yh - w.centre);
  const double c = std::cos(theta), s = std::sin(theta);
  const bool inside = rest.y > w.range_min && rest.y < w.range_max;
  const double a = inside ? 1.0 - w.rate * rest.z : 1.0;
  mat3 m(1.0);  // column-major: m[col][row]
  m[1][1] = c / a;
  m[2][1] = s / a;
  m[1][2] = -s;
  m[2][2] = c;
  return m;
}

vec3 unbend(const Bend& w, vec3 p) {
  if (w.rate == 0.0) return p;
  const double k = w.rate;
  const double u = p.y - w.centre;
  const double v = 1.0 / k - p.z;
  // For k < 0 the centre of curvature lies below: flip both so theta stays continuous.
  const double theta0 = k > 0 ? std::atan2(u, v) : std::atan2(-u, -v);
  const double t_min = k * (w.range_min - w.centre);
  const double t_max = k * (w.range_max - w.centre);
  const double lo = std::min(t_min, t_max), hi = std::max(t_min, t_max);
  vec3 rest{0.0};
  bool found = false;
  // Bends past 180 degrees need the angle unwrapped into the range.
  for (int m = -2; m <= 2 && !found; ++m) {
    const double theta = theta0 + 2.0 * kPi * m;
    if (theta < lo || theta > hi) continue;
    const double r = std::sqrt(u * u + v * v);
    rest = {p.x, w.centre + theta / k, 1.0 / k - (k > 0 ? r : -r)};
    found = true;
  }
  if (!found) {
    // Past the range the shape continued rigidly from one end; the end whose rigid
    // continuation runs outwards (D >= 0 past ymax, D <= 0 before ymin) made p.
    double best = std::numeric_limits<double>::infinity();
    for (int end = 0; end < 2; ++end) {
      const double yh = end == 0 ? w.range_max : w.range_min;
      const double t = k * (yh - w.centre);
      const double c = std::cos(t), s = std::sin(t);
      const double d = c * u - s * v;       // distance past the end along the axis
      const double depth = s * u + c * v;   // 1/k - z: positive on the valid side for k > 0
      const double violation = (end == 0 ? std::max(0.0, -d) : std::max(0.0, d)) +
                               std::max(0.0, -(k > 0 ? depth : -depth));
      // Between two consistent ends, the one nearer in angle made p.
      const double turn = std::abs(std::remainder(theta0 - t, 2.0 * kPi));
      const double score = violation + 1e-9 * turn;
      if (score < best) {
        best = score;
        rest = {p.x, yh + d, 1.0 / k - depth};
      }
    }
  }
  return rest;
}

Box rest_region(const Bend&, const Box& world) { return keeping_axis(world, 0); }

Box world_bounds(const Bend& w, const Box& child) {
  if (child.empty() || w.rate == 0.0) return child;
  Box out;
  const double k = w.rate;
  // Parts below and above the range move rigidly: their corners bound them exactly.
  auto rigid_part = [&](double y0, double y1) {
    if (y0 > y1) return;
    const Box part{{child.lo.x, y0, child.lo.z}, {child.hi.x, y1, child.hi.z}};
    for (const vec3& c : part.corners()) out.expand(to_world(w, c));
  };
  rigid_part(child.lo.y, std::min(child.hi.y, w.range_min));
  rigid_part(std::max(child.lo.y, w.range_max), child.hi.y);
  // The part inside the range lies in an annular sector around the centre of curvature.
  const double y0 = std::max(child.lo.y, w.range_min), y1 = std::min(child.hi.y, w.range_max);
  if (y0 <= y1) {
    const double t0 = k * (y0 - w.centre), t1 = k * (y1 - w.centre);
    std::vector<double> angles{t0, t1};
    const double lo = std::min(t0, t1), hi = std::max(t0, t1);
    for (int m = static_cast<int>(std::floor(lo / (kPi / 2))); m <= static_cast<int>(std::ceil(hi / (kPi / 2))); ++m) {
      const double a = m * (kPi / 2);
      if (a > lo && a < hi) angles.push_back(a);
    }
    for (double wz : {child.lo.z - 1.0 / k, child.hi.z - 1.0 / k}) {
      for (double a : angles) {
        const double yy = w.centre - std::sin(a) * wz;
        const double zz = 1.0 / k + std::cos(a) * wz;
        out.expand(vec3{child.lo.x, yy, zz});
        out.expand(vec3{child.hi.x, yy, zz});
      }
    }
  }
  return out;
}

}  // namespace reef

namespace reef {

BendEnds bend_ends(const Bend& w) {
  const double t_min = w.rate * (w.range_min - w.centre), t_max = w.rate * (w.range_max - w.centre);
  return {std::cos(t_min), std::sin(t_min), std::cos(t_max), std::sin(t_max)};
}

int rest_points(const Bend& w, vec3 p, std::array<vec3, 4>& out) { return bend_preimages(w, bend_ends(w), p, out); }

int bend_preimages(const Bend& w, const BendEnds& ends, vec3 p, std::array<vec3, 4>& out, const Box* keep) {
  int n = 0;
  const auto emit = [&](vec3 q) {
    if (!keep || keep->contains(q)) out[n++] = q;
  };
  if (w.rate == 0.0) {
    emit(p);
    return n;
  }
  // The bend keeps x: beside the kept box there is no preimage to find.
  if (keep && (p.x < keep->lo.x || p.x > keep->hi.x)) return 0;
  const double k = w.rate;
  const double u = p.y - w.centre;
  const double v = 1.0 / k - p.z;
  // Past the ends the shape moves rigidly, so any depth is valid there.
  std::array<double, 2> along{};
  std::array<bool, 2> outward{};
  for (int end = 0; end < 2; ++end) {
    const double c = end == 0 ? ends.cos_max : ends.cos_min, s = end == 0 ? ends.sin_max : ends.sin_min;
    along[end] = c * u - s * v;
    outward[end] = end == 0 ? along[end] > 0 : along[end] < 0;
  }
  const double r = std::sqrt(u * u + v * v);
  const double depth = 1.0 / k - (k > 0 ? r : -r);  // every arc preimage's z
  bool on_arc = false;
  // Without an end to fall back on, the angle decides whether the point has any preimage.
  if (!keep || (depth >= keep->lo.z && depth <= keep->hi.z) || !(outward[0] || outward[1])) {
    const double theta0 = k > 0 ? std::atan2(u, v) : std::atan2(-u, -v);
    const double t_min = k * (w.range_min - w.centre);
    const double t_max = k * (w.range_max - w.centre);
    const double lo = std::min(t_min, t_max), hi = std::max(t_min, t_max);
    int arcs = 0;
    for (int m = -2; m <= 2 && arcs < 2; ++m) {
      const double theta = theta0 + 2.0 * kPi * m;
      if (theta >= lo && theta <= hi) {
        ++arcs;
        emit({p.x, w.centre + theta / k, depth});
      }
    }
    on_arc = arcs > 0;
  }
  for (int end = 0; end < 2; ++end) {
    if (!outward[end]) continue;
    const double yh = end == 0 ? w.range_max : w.range_min;
    const double c = end == 0 ? ends.cos_max : ends.cos_min, s = end == 0 ? ends.sin_max : ends.sin_min;
    emit({p.x, yh + along[end], 1.0 / k - (s * u + c * v)});
  }
  if (!on_arc && !outward[0] && !outward[1]) emit(unbend(w, p));
  return n;
}

// 1: the sizing follows only affine scales, as a bend stretches lengths unevenly.
double length_scale(const Bend&) { return 1.0; }

void write_params(const Bend& w, ParamWriter& out) {
  out.number("rate", w.rate);
  out.number("centre", w.centre);
  const double range[] = {w.range_min, w.range_max};
  out.numbers("range", range);
}

Bend build(std::type_identity<Bend>, ParamReader& in) {
  const std::vector<double> range = in.numbers("range");
  const double angle = in.number("angle") * kPi / 180.0;
  if (range.size() == 2 && range[1] <= range[0])
    in.error("range", ParamError::semantic, "the range's low end must be below its high end");
  Bend b;
  if (range.size() == 2 && range[1] > range[0]) b = Bend{angle / (range[1] - range[0]), range[0], range[0], range[1]};
  if (!std::isfinite(b.rate)) {  // a range too short for any double rate (1e-320 wide)
    in.error("range", ParamError::semantic, "the range is too short to bend over: its high end must exceed its low end by more");
    b = Bend{};
  }
  return b;
}

void check_child(const Bend& w, const Box& child, ParamReader& in) {
  if (w.rate == 0) return;
  const double limit = 1.0 / std::abs(w.rate);
  const double reach = w.rate > 0 ? child.hi.z : -child.lo.z;
  if (!child.empty() && reach >= limit)
    in.error("angle", ParamError::semantic,
             "the bend folds the shape onto itself: over this range its centre of curvature lies " + format_number(limit) +
                 " from the axis, inside the shape (which reaches " + format_number(reach) +
                 "); bend less or over a longer range");
}

}  // namespace reef
