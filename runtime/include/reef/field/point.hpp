#pragma once
#include "reef/field/skeletal.hpp"

namespace reef {

// A sphere: the skeleton is one point.
struct Point {
  static constexpr KindInfo info{"point", 1, KindRole::primitive};
  vec3 centre{0.0};
  SkeletalShape shape;
};

FieldSample sample(const Point& prim, vec3 p);
double value(const Point& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Point& prim);
void sizing_hint(const Point& prim, std::vector<SizingPiece>& out);
void write_params(const Point& prim, ParamWriter& out);

}  // namespace reef
