#include "reef/field/lathe.hpp"

#include <algorithm>
#include <cmath>

#include "reef/format.hpp"

namespace reef {

namespace {

constexpr int kSamplesPerSpan = 12;

// Fritsch-Butland slopes: zero at a local extremum, a weighted harmonic mean of the
// neighbouring secants elsewhere, so the cubic is monotone between its points.
std::vector<double> monotone_slopes(const std::vector<double>& y, const std::vector<double>& r) {
  const std::size_t n = y.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  std::vector<double> h(n - 1), d(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) h[k] = y[k + 1] - y[k], d[k] = (r[k + 1] - r[k]) / h[k];
  m.front() = d.front();
  m.back() = d.back();
  for (std::size_t k = 1; k + 1 < n; ++k)
    if (d[k - 1] * d[k] > 0)
      m[k] = 3 * (h[k - 1] + h[k]) / ((2 * h[k] + h[k - 1]) / d[k - 1] + (h[k] + 2 * h[k - 1]) / d[k]);
  return m;
}

struct Meridian {
  double r, y;
};

// The closest point of the skeleton's meridian region to (rho, y), rho >= 0: the point
// itself inside, else the nearest on the outline or a cap (never the axis, inside).
Meridian closest_meridian(const Lathe& L, double rho, double y) {
  const std::vector<double>& R = L.outline_r;
  const std::vector<double>& Y = L.outline_y;
  const std::size_t n = Y.size();
  if (y >= Y.front() && y <= Y.back() && rho <= L.radius_at(y)) return {rho, y};
  Meridian best{std::clamp(rho, 0.0, R.front()), Y.front()};
  double best_d2 = (best.r - rho) * (best.r - rho) + (best.y - y) * (best.y - y);
  const Meridian top{std::clamp(rho, 0.0, R.back()), Y.back()};
  if (const double d2 = (top.r - rho) * (top.r - rho) + (top.y - y) * (top.y - y); d2 < best_d2) best = top, best_d2 = d2;
  auto segment = [&](std::size_t i) {
    const double ar = R[i], ay = Y[i], br = R[i + 1], by = Y[i + 1];
    const double er = br - ar, ey = by - ay, len2 = er * er + ey * ey;
    const double t = len2 > 0 ? std::clamp(((rho - ar) * er + (y - ay) * ey) / len2, 0.0, 1.0) : 0.0;
    const double qr = ar + t * er, qy = ay + t * ey;
    const double d2 = (qr - rho) * (qr - rho) + (qy - y) * (qy - y);
    if (d2 < best_d2) best = {qr, qy}, best_d2 = d2;
  };
  // Outward from the segment at y's height: a segment further in y than the best so far
  // cannot be nearer.
  const std::size_t start = std::min<std::size_t>(
      n - 2, static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, std::upper_bound(Y.begin(), Y.end(), y) - Y.begin() - 1)));
  for (std::size_t i = start; i + 1 < n; ++i) {
    const double gap = Y[i] - y;
    if (gap > 0 && gap * gap > best_d2) break;
    segment(i);
  }
  for (std::size_t i = start; i-- > 0;) {
    const double gap = y - Y[i + 1];
    if (gap > 0 && gap * gap > best_d2) break;
    segment(i);
  }
  return best;
}

vec3 closest(const Lathe& L, vec3 p) {
  const double rho = std::hypot(p.x, p.z);
  const Meridian m = closest_meridian(L, rho, p.y);
  if (rho < 1e-300) return {m.r, m.y, 0.0};
  const double s = m.r / rho;
  return {p.x * s, m.y, p.z * s};
}

}  // namespace

void Lathe::prepare() {
  outline_r.clear();
  outline_y.clear();
  const std::vector<double> m = monotone_slopes(heights, radii);
  for (std::size_t k = 0; k + 1 < heights.size(); ++k) {
    const double h = heights[k + 1] - heights[k];
    for (int i = 0; i < kSamplesPerSpan; ++i) {
      const double t = double(i) / kSamplesPerSpan, t2 = t * t, t3 = t2 * t;
      const double r = (2 * t3 - 3 * t2 + 1) * radii[k] + (t3 - 2 * t2 + t) * h * m[k] + (-2 * t3 + 3 * t2) * radii[k + 1] +
                       (t3 - t2) * h * m[k + 1];
      outline_r.push_back(std::max(0.0, r));
      outline_y.push_back(heights[k] + t * h);
    }
  }
  outline_r.push_back(radii.back());
  outline_y.push_back(heights.back());
}

double Lathe::radius_at(double y) const {
  if (outline_y.empty() || y < outline_y.front() || y > outline_y.back()) return 0.0;
  const std::size_t i = std::min<std::size_t>(
      outline_y.size() - 2,
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, std::upper_bound(outline_y.begin(), outline_y.end(), y) - outline_y.begin() - 1)));
  const double t = (y - outline_y[i]) / (outline_y[i + 1] - outline_y[i]);
  return outline_r[i] + t * (outline_r[i + 1] - outline_r[i]);
}

Lathe make_lathe(std::vector<double> heights, std::vector<double> radii, SkeletalShape shape) {
  Lathe l;
  l.heights = std::move(heights);
  l.radii = std::move(radii);
  l.shape = shape;
  l.prepare();
  return l;
}

FieldSample sample(const Lathe& prim, vec3 p) {
  return skeletal_sample(prim.shape.kernel, prim.shape.support(), p, closest(prim, p));
}

double value(const Lathe& prim, vec3 p) {
  return skeletal_value(prim.shape.kernel, prim.shape.support(), p, closest(prim, p));
}

double axis_parameter(const Lathe& prim, vec3 p) {
  const double lo = prim.heights.front(), hi = prim.heights.back();
  return hi > lo ? std::clamp((p.y - lo) / (hi - lo), 0.0, 1.0) : 0.0;
}

Box bounds(const Lathe& prim) {
  const double r = prim.outline_r.empty() ? 0.0 : *std::max_element(prim.outline_r.begin(), prim.outline_r.end());
  return Box{vec3(-r, prim.heights.front(), -r), vec3(r, prim.heights.back(), r)}.grown(prim.shape.support());
}

// One piece per span: the rims (the first and last spans) as fine as the rounding, the
// rest by their own girth, never finer than the rounding.
void sizing_hint(const Lathe& prim, std::vector<SizingPiece>& out) {
  const std::size_t n = prim.heights.size();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    double lo_r = std::numeric_limits<double>::infinity(), hi_r = 0;
    for (std::size_t i = k * kSamplesPerSpan; i <= (k + 1) * kSamplesPerSpan && i < prim.outline_r.size(); ++i)
      lo_r = std::min(lo_r, prim.outline_r[i]), hi_r = std::max(hi_r, prim.outline_r[i]);
    const bool rim = k == 0 || k + 2 == n;
    const double radius = rim ? prim.shape.radius : std::max(prim.shape.radius, 0.35 * (lo_r + prim.shape.radius));
    const Box ring{vec3(-hi_r, prim.heights[k], -hi_r), vec3(hi_r, prim.heights[k + 1], hi_r)};
    out.push_back({ring.grown(prim.shape.radius), radius});
  }
}

void write_params(const Lathe& prim, ParamWriter& out) {
  out.numbers("heights", prim.heights);
  out.numbers("radii", prim.radii);
  write_shape(prim.shape, out);
}

Lathe build(std::type_identity<Lathe>, ParamReader& in) {
  std::vector<double> heights = in.numbers("heights"), radii = in.numbers("radii");
  if (heights.size() < 2) in.error("heights", ParamError::semantic, "a lathe's profile needs at least 2 points");
  if (radii.size() != heights.size())
    in.error("radii", ParamError::semantic,
             "found " + std::to_string(radii.size()) + " radii, expected one per height (" + std::to_string(heights.size()) + ")");
  for (std::size_t i = 1; i < heights.size(); ++i)
    if (!(heights[i] > heights[i - 1])) {
      in.error("heights", i, ParamError::semantic,
               "found " + format_number(heights[i]) + ", expected more than the height before it (" +
                   format_number(heights[i - 1]) + ")");
      break;
    }
  if (heights.size() < 2 || radii.size() != heights.size()) heights = {0, 1}, radii = {1, 1};
  return make_lathe(std::move(heights), std::move(radii), read_shape(in, in.number("rounding")));
}

}  // namespace reef
