#pragma once
#include "reef/field/skeletal.hpp"

namespace reef {

// A torus: the skeleton is a circle of radius ring_radius around centre, in the plane
// perpendicular to normal.
struct Circle {
  static constexpr KindInfo info{"circle", 4, KindRole::primitive};
  vec3 centre{0.0};
  vec3 normal{0.0, 1.0, 0.0};
  double ring_radius = 1.0;
  SkeletalShape shape;
};

FieldSample sample(const Circle& prim, vec3 p);
double value(const Circle& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Circle& prim);
void sizing_hint(const Circle& prim, std::vector<SizingPiece>& out);
void write_params(const Circle& prim, ParamWriter& out);

}  // namespace reef
