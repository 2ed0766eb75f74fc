#include "reef/field/segment.hpp"

namespace reef {

namespace {
vec3 closest(const Segment& prim, vec3 p) {
  const vec3 ab = prim.b - prim.a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - prim.a, ab) / len2, 0.0, 1.0) : 0.0;
  return prim.a + t * ab;
}
}  // namespace

FieldSample sample(const Segment& prim, vec3 p) {
  return skeletal_sample(prim.shape.kernel, prim.shape.support(), p, closest(prim, p));
}

double value(const Segment& prim, vec3 p) {
  return skeletal_value(prim.shape.kernel, prim.shape.support(), p, closest(prim, p));
}

double axis_parameter(const Segment& prim, vec3 p) { return along_axis(prim.a, prim.b, p); }

Box bounds(const Segment& prim) {
  Box box;
  box.expand(prim.a);
  box.expand(prim.b);
  return box.grown(prim.shape.support());
}

void sizing_hint(const Segment& prim, std::vector<SizingPiece>& out) {
  Box b;
  b.expand(prim.a);
  b.expand(prim.b);
  skeletal_sizing(b, prim.shape, out);
}

void write_params(const Segment& prim, ParamWriter& out) {
  out.vector("a", prim.a);
  out.vector("b", prim.b);
  write_shape(prim.shape, out);
}

Segment build(std::type_identity<Segment>, ParamReader& in) {
  return Segment{in.vector("a"), in.vector("b"), read_shape(in, in.number("radius"))};
}

}  // namespace reef
