#include "reef/field/segment.hpp"

namespace reef {

FieldSample sample(const Segment& prim, vec3 p) {
  const vec3 ab = prim.b - prim.a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - prim.a, ab) / len2, 0.0, 1.0) : 0.0;
  return skeletal_sample(prim.shape.kernel, prim.shape.support(), p, prim.a + t * ab);
}

Box bounds(const Segment& prim) {
  Box box;
  box.expand(prim.a);
  box.expand(prim.b);
  return box.grown(prim.shape.support());
}

}  // namespace reef
