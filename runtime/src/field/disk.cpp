#include "reef/field/disk.hpp"
#include "reef/format.hpp"

namespace reef {

namespace {
vec3 closest(const Disk& prim, vec3 p) {
  const vec3 n = glm::normalize(prim.normal);
  const vec3 rel = p - prim.centre;
  const vec3 v = rel - glm::dot(rel, n) * n;
  const double len = glm::length(v);
  return len <= prim.disk_radius ? prim.centre + v : prim.centre + (prim.disk_radius / len) * v;
}
}  // namespace

FieldSample sample(const Disk& prim, vec3 p) {
  return skeletal_sample(prim.shape.kernel, prim.shape.support(), p, closest(prim, p));
}

double value(const Disk& prim, vec3 p) { return skeletal_value(prim.shape.kernel, prim.shape.support(), p, closest(prim, p)); }

Box bounds(const Disk& prim) {
  const vec3 n = glm::normalize(prim.normal);
  const vec3 ext = prim.disk_radius * glm::sqrt(glm::max(vec3(0.0), vec3(1.0) - n * n));
  return Box{prim.centre - ext, prim.centre + ext}.grown(prim.shape.support());
}

void sizing_hint(const Disk& prim, std::vector<SizingPiece>& out) {
  skeletal_sizing(bounds(prim).grown(-prim.shape.support()), prim.shape, out);
}

void write_params(const Disk& prim, ParamWriter& out) {
  out.vector("centre", prim.centre);
  out.vector("normal", prim.normal);
  out.number("disk_radius", prim.disk_radius);
  write_shape(prim.shape, out);
}

Disk build(std::type_identity<Disk>, ParamReader& in) {
  const double radius = in.number("radius"), thickness = in.number("thickness");
  if (thickness / 2 >= radius)
    in.error("thickness", ParamError::semantic,
             "the disk is thicker than it is wide: found thickness " + format_number(thickness) +
                 ", expected below 2 x radius = " + format_number(2 * radius));
  return Disk{in.vector("centre"), in.vector("normal"), std::max(0.0, radius - thickness / 2), read_shape(in, thickness / 2)};
}

}  // namespace reef
