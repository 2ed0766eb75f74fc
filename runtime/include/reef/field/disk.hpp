#pragma once
#include "reef/field/skeletal.hpp"

namespace reef {

// A rounded slab: the skeleton is a filled disk of radius disk_radius.
struct Disk {
  static constexpr KindInfo info{"disk", 5, KindRole::primitive};
  vec3 centre{0.0};
  vec3 normal{0.0, 1.0, 0.0};
  double disk_radius = 1.0;
  SkeletalShape shape;
};

FieldSample sample(const Disk& prim, vec3 p);
double value(const Disk& prim, vec3 p);  // F alone, for the mesher
Box bounds(const Disk& prim);
void sizing_hint(const Disk& prim, std::vector<SizingPiece>& out);
void write_params(const Disk& prim, ParamWriter& out);

}  // namespace reef
