#pragma once
#include "reef/field/skeletal.hpp"

namespace reef {

// A rounded cylinder: the skeleton is a solid cylinder (base, unit axis, skeleton radius,
// height); the surface lies shape.radius outside it.
struct Cylinder {
  static constexpr KindInfo info{"cylinder", 6, KindRole::primitive};
  vec3 base{0.0};
  vec3 axis{0.0, 1.0, 0.0};
  double skeleton_radius = 1.0;
  double height = 1.0;
  SkeletalShape shape;
};

FieldSample sample(const Cylinder& prim, vec3 p);
double value(const Cylinder& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Cylinder& prim);
void sizing_hint(const Cylinder& prim, std::vector<SizingPiece>& out);
void write_params(const Cylinder& prim, ParamWriter& out);

}  // namespace reef
