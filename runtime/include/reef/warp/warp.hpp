#pragma once
#include "reef/math.hpp"

namespace reef {

// A warp maps a query point p to the point W(p) at which its child is evaluated, with
// the Jacobian J = dW/dp so that grad(F o W) = J^T grad F.
struct WarpedPoint {
  vec3 point;
  mat3 jacobian;
};

}  // namespace reef
