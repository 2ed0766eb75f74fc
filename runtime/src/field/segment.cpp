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

Box bounds(const Segment& prim) {
  Box box;
  box.expand(prim.a);
  box.expand(prim.b);
  return box.grown(prim.shape.support());
}

}  // namespace reef
