#pragma once
// A feature a generator placed on a node (a tentacle's tip, a bump, an arm's tip), kept on
// that node so that the warps above it move it as they move the node.
#include <string>

#include "reef/math.hpp"

namespace reef {

struct NodeFeature {
  std::string kind;     // "tentacle_tip", "bump", ...
  int group = 0;        // e.g. the tentacle's cycle, innermost 0
  vec3 position{0.0};   // in the space of the node's field
  vec3 direction{0.0};  // the surface normal there, or the feature's axis; zero for none
  double radius = 0.0;
  double length = 0.0;  // a tentacle's or an arm's length along its axis
  double depth = 0.0;   // how far below the surface a bump's centre was pushed
  double angle_degrees = 0.0;  // an arm's azimuth
  double area = 0.0;    // the surface area a bump grid covered (on the first bump of an arm)
};

}  // namespace reef
