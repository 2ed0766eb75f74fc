#include "reef/warp/taper.hpp"

namespace reef {

vec3 to_world(const Taper& w, vec3 p) {
  const double s = w.scale_at(p.y);
  return {p.x * s, p.y, p.z * s};
}

WarpedPoint to_rest(const Taper& w, vec3 p) {
  const double s = w.scale_at(p.y);
  const vec3 q{p.x / s, p.y, p.z / s};
  mat3 j(1.0);  // column-major: j[col][row]
  j[0][0] = 1.0 / s;
  j[2][2] = 1.0 / s;
  j[1][0] = -q.x * w.rate / s;
  j[1][2] = -q.z * w.rate / s;
  return {q, j};
}

Box rest_region(const Taper&, const Box& world) { return keeping_axis(world, 1); }

Box world_bounds(const Taper& w, const Box& child) {
  if (child.empty()) return child;
  // x * s(y) is bilinear in (x, y): its extremes over a box lie at the corners.
  Box out;
  for (const vec3& c : child.corners()) out.expand(to_world(w, c));
  return out;
}

// 1: the sizing follows only affine scales, as a taper stretches lengths unevenly.
double length_scale(const Taper&) { return 1.0; }

void write_params(const Taper& w, ParamWriter& out) { out.number("rate", w.rate); }

Taper build(std::type_identity<Taper>, ParamReader& in) { return Taper{in.number("rate")}; }

void check_child(const Taper& w, const Box& child, ParamReader& in) {
  if (!child.empty() && std::min(w.scale_at(child.lo.y), w.scale_at(child.hi.y)) <= 0.05)
    in.error("rate", ParamError::semantic, "the taper's scale 1 + rate * y falls to zero within the shape: reduce the rate");
}

}  // namespace reef
