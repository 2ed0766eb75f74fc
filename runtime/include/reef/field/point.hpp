#pragma once
#include "reef/field/skeletal.hpp"

namespace reef {

// A sphere: the skeleton is one point.
struct Point {
  vec3 centre{0.0};
  SkeletalShape shape;
};

FieldSample sample(const Point& prim, vec3 p);
double value(const Point& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Point& prim);

}  // namespace reef
