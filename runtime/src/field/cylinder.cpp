#include "reef/field/cylinder.hpp"
#include "reef/format.hpp"

namespace reef {

namespace {
vec3 closest(const Cylinder& prim, vec3 p) {
  const vec3 a = glm::normalize(prim.axis);
  const vec3 rel = p - prim.base;
  const double y = glm::dot(rel, a);
  const vec3 v = rel - y * a;
  const double len = glm::length(v);
  vec3 q = prim.base + std::clamp(y, 0.0, prim.height) * a;
  if (len > prim.skeleton_radius) q += (prim.skeleton_radius / len) * v;
  else q += v;
  return q;
}
}  // namespace

FieldSample sample(const Cylinder& prim, vec3 p) {
  return skeletal_sample(prim.shape.kernel, prim.shape.support(), p, closest(prim, p));
}

double value(const Cylinder& prim, vec3 p) {
  return skeletal_value(prim.shape.kernel, prim.shape.support(), p, closest(prim, p));
}

double axis_parameter(const Cylinder& prim, vec3 p) { return along_axis(prim.base, prim.base + prim.height * glm::normalize(prim.axis), p); }

Box bounds(const Cylinder& prim) {
  const vec3 a = glm::normalize(prim.axis);
  const vec3 ext = prim.skeleton_radius * glm::sqrt(glm::max(vec3(0.0), vec3(1.0) - a * a));
  Box box;
  box.expand(Box{prim.base - ext, prim.base + ext});
  const vec3 top = prim.base + prim.height * a;
  box.expand(Box{top - ext, top + ext});
  return box.grown(prim.shape.support());
}

void sizing_hint(const Cylinder& prim, std::vector<SizingPiece>& out) {
  skeletal_sizing(bounds(prim).grown(-prim.shape.support()), prim.shape, out);
}

void write_params(const Cylinder& prim, ParamWriter& out) {
  out.vector("base", prim.base);
  out.vector("axis", prim.axis);
  out.number("skeleton_radius", prim.skeleton_radius);
  out.number("height", prim.height);
  write_shape(prim.shape, out);
}

Cylinder build(std::type_identity<Cylinder>, ParamReader& in) {
  const double h = in.number("height"), radius = in.number("radius"), round = in.number("rounding");
  if (round >= radius)
    in.error("rounding", ParamError::semantic,
             "found rounding " + format_number(round) + ", expected less than the radius " + format_number(radius));
  if (2 * round > h)
    in.error("rounding", ParamError::semantic,
             "found rounding " + format_number(round) + ", expected at most half the height " + format_number(h) + " (" +
                 format_number(h / 2) + ")");
  const vec3 given = in.vector("axis");
  const vec3 axis = glm::length(given) > 0 ? glm::normalize(given) : vec3(0, 1, 0);
  return Cylinder{in.vector("base") + round * axis, axis, std::max(0.0, radius - round), std::max(0.0, h - 2 * round),
                  read_shape(in, round)};
}

}  // namespace reef
