#include "reef/field/point.hpp"

namespace reef {

FieldSample sample(const Point& prim, vec3 p) {
  return skeletal_sample(prim.shape.kernel, prim.shape.support(), p, prim.centre);
}

double value(const Point& prim, vec3 p) { return skeletal_value(prim.shape.kernel, prim.shape.support(), p, prim.centre); }

Box bounds(const Point& prim) { return Box::around(prim.centre, prim.shape.support()); }

// A point is a bump's whole cap, not a tube: it needs about twice the resolution.
void sizing_hint(const Point& prim, std::vector<SizingPiece>& out) {
  out.push_back({Box::around(prim.centre, prim.shape.radius), prim.shape.radius * 0.55});
}

void write_params(const Point& prim, ParamWriter& out) {
  out.vector("centre", prim.centre);
  write_shape(prim.shape, out);
}

Point build(std::type_identity<Point>, ParamReader& in) {
  return Point{in.vector("centre"), read_shape(in, in.number("radius"))};
}

}  // namespace reef
