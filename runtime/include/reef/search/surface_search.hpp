#pragma once
#include <functional>
#include <optional>

#include "reef/math.hpp"

namespace reef {

struct SurfaceSearchSettings {
  double step = 0.05;               // march step along the normal; below the thinnest part
  double tolerance = 1e-6;          // stop when |F - T| is below it
  int max_steps = 4000;             // march steps before giving up
  int max_bisections = 200;         // bisection steps before giving up
  vec3 fallback_direction{0, 1, 0};  // outward guess where the gradient vanishes
  vec3 reference_axis{0, 1, 0};     // the tangent is this axis projected on the tangent plane
};

struct SurfacePoint {
  vec3 point;
  vec3 normal;     // outward, -grad F / |grad F|
  vec3 tangent;    // reference axis projected onto the tangent plane
  vec3 bitangent;  // normal x tangent
  int evaluations = 0;
};

using FieldFunction = std::function<FieldSample(vec3)>;

// The paper's search (section 5.1): from p, walk along the normal towards the surface
// until F - T changes sign, then bisect. nullopt when no sign change is found.
std::optional<SurfacePoint> find_surface(const FieldFunction& field, vec3 start, const SurfaceSearchSettings& settings);

// Tangent frame at a surface point with the given outward normal.
SurfacePoint frame_at(vec3 point, vec3 normal, vec3 reference_axis);

}  // namespace reef
