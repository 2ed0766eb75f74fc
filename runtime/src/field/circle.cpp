#include "reef/field/circle.hpp"

#include <cmath>

namespace reef {

namespace {

// Where p lies against the circle: its closest circle point, unless p is on the axis,
// where every circle point is closest.
struct Nearest {
  vec3 axis;            // the unit normal
  vec3 rel;             // p - centre
  bool on_axis;
  vec3 point;           // the closest circle point, off the axis
  double axis_s = 0.0;  // on the axis: d^2 / R^2, the same for every circle point
};

Nearest nearest(const Circle& prim, vec3 p, double support) {
  Nearest out{glm::normalize(prim.normal), p - prim.centre, false, vec3(0.0)};
  const vec3 v = out.rel - glm::dot(out.rel, out.axis) * out.axis;
  const double len = glm::length(v);
  if (len > 1e-300) {
    out.point = prim.centre + (prim.ring_radius / len) * v;
  } else {
    out.on_axis = true;
    out.axis_s = (prim.ring_radius * prim.ring_radius + glm::dot(out.rel, out.rel)) / (support * support);
  }
  return out;
}

}  // namespace

FieldSample sample(const Circle& prim, vec3 p) {
  const double support = prim.shape.support();
  const Nearest q = nearest(prim, p, support);
  if (!q.on_axis) return skeletal_sample(prim.shape.kernel, support, p, q.point);
  // The gradient of d^2 points along the axis there.
  const double inv_r2 = 1.0 / (support * support);
  const KernelValue k = kernel_at(prim.shape.kernel, q.axis_s);
  return {k.value, (2.0 * k.derivative * inv_r2 * glm::dot(q.rel, q.axis)) * q.axis};
}

double value(const Circle& prim, vec3 p) {
  const double support = prim.shape.support();
  const Nearest q = nearest(prim, p, support);
  return q.on_axis ? kernel_value(prim.shape.kernel, q.axis_s) : skeletal_value(prim.shape.kernel, support, p, q.point);
}

Box bounds(const Circle& prim) {
  const vec3 n = glm::normalize(prim.normal);
  // Extent of a circle along each axis: rho * sqrt(1 - n_i^2).
  const vec3 ext = prim.ring_radius * glm::sqrt(glm::max(vec3(0.0), vec3(1.0) - n * n));
  return Box{prim.centre - ext, prim.centre + ext}.grown(prim.shape.support());
}

void sizing_hint(const Circle& prim, std::vector<SizingPiece>& out) {
  skeletal_sizing(bounds(prim).grown(-prim.shape.support()), prim.shape, out);
}

void write_params(const Circle& prim, ParamWriter& out) {
  out.vector("centre", prim.centre);
  out.vector("normal", prim.normal);
  out.number("ring_radius", prim.ring_radius);
  write_shape(prim.shape, out);
}

Circle build(std::type_identity<Circle>, ParamReader& in) {
  return Circle{in.vector("centre"), in.vector("normal"), in.number("ring_radius"), read_shape(in, in.number("radius"))};
}

}  // namespace reef
