#pragma once
#include "reef/field/skeletal.hpp"

namespace reef {

// A capsule: the skeleton is the line segment a-b.
struct Segment {
  static constexpr KindInfo info{"segment", 2, KindRole::primitive};
  vec3 a{0.0};
  vec3 b{0.0, 1.0, 0.0};
  SkeletalShape shape;
};

FieldSample sample(const Segment& prim, vec3 p);
double value(const Segment& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Segment& prim);
void sizing_hint(const Segment& prim, std::vector<SizingPiece>& out);
void write_params(const Segment& prim, ParamWriter& out);

}  // namespace reef
