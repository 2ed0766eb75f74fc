#include "reef/field/point.hpp"

namespace reef {

FieldSample sample(const Point& prim, vec3 p) {
  return skeletal_sample(prim.shape.kernel, prim.shape.support(), p, prim.centre);
}

double value(const Point& prim, vec3 p) { return skeletal_value(prim.shape.kernel, prim.shape.support(), p, prim.centre); }

Box bounds(const Point& prim) { return Box::around(prim.centre, prim.shape.support()); }

}  // namespace reef
