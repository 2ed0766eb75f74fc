#include "reef/warp/twist.hpp"

#include <cmath>

namespace reef {

vec3 to_world(const Twist& w, vec3 p) {
  const double t = w.rate * p.y;
  const double c = std::cos(t), s = std::sin(t);
  return {c * p.x - s * p.z, p.y, s * p.x + c * p.z};
}

WarpedPoint to_rest(const Twist& w, vec3 p) {
  const double t = w.rate * p.y;
  const double c = std::cos(t), s = std::sin(t);
  const vec3 q{c * p.x + s * p.z, p.y, -s * p.x + c * p.z};
  mat3 j(1.0);  // column-major: j[col][row]
  j[0][0] = c;
  j[0][2] = -s;
  j[2][0] = s;
  j[2][2] = c;
  j[1][0] = w.rate * q.z;
  j[1][2] = -w.rate * q.x;
  return {q, j};
}

Box rest_region(const Twist&, const Box& world) { return keeping_axis(world, 1); }

Box world_bounds(const Twist& w, const Box& child) {
  if (child.empty() || w.rate == 0.0) return child;
  // Any rotation about y keeps a point within the cylinder through the farthest corner.
  double r2 = 0.0;
  for (const vec3& c : child.corners()) r2 = std::max(r2, c.x * c.x + c.z * c.z);
  const double r = std::sqrt(r2);
  return {{-r, child.lo.y, -r}, {r, child.hi.y, r}};
}

// 1: the sizing follows only affine scales, as a twist stretches lengths unevenly.
double length_scale(const Twist&) { return 1.0; }

void write_params(const Twist& w, ParamWriter& out) { out.number("rate", w.rate); }

Twist build(std::type_identity<Twist>, ParamReader& in) { return Twist{in.number("rate") * kPi / 180.0}; }

// A twist turns each cross-section rigidly: invertible at any rate.
void check_child(const Twist&, const Box&, ParamReader&) {}

}  // namespace reef
