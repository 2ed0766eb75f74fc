#pragma once
#include <array>

#include "reef/warp/warp.hpp"

namespace reef {

// Barr's bend of the y axis towards +z: rate k (radians per unit length), centre y0,
// applied over [ymin, ymax]; outside the range the shape continues rigidly.
struct Bend {
  static constexpr KindInfo info{"bend", 65, KindRole::warp};
  static constexpr std::string_view description =
      "Barr's bend of the y axis towards +z over a range of y.";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "angle", .type = ParamType::number, .description = "Total bend angle over the range, degrees.", .low = ParamLimit{-270}, .high = ParamLimit{270}, .required = true},
      Param{.key = "range", .type = ParamType::range, .description = "The [low, high] range of y that bends; outside it the shape continues rigidly.", .required = true},
  });
  double rate = 0.0;
  double centre = 0.0;
  double range_min = 0.0;
  double range_max = 1.0;
  // Total bend angle in radians.
  double angle() const { return rate * (range_max - range_min); }
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Bend build(std::type_identity<Bend>, ParamReader& in);
// Whether the warp stays invertible over its child's bounds; reports through `in` when not.
void check_child(const Bend& w, const Box& child, ParamReader& in);

WarpedPoint to_rest(const Bend& w, vec3 p);   // the inverse bend, one rest point of p
vec3 unbend(const Bend& w, vec3 p);        // the same point without the Jacobian
mat3 inverse_jacobian(const Bend& w, vec3 rest);  // d(unbend)/dp, given the rest point
// Every rest point that the bend carries to p: more than one where a large bend brings a
// part of the shape round onto another, whose field is then the largest of theirs. (A warp
// that can fold space says so by having rest_points; the colour lookup asks for them.)
int rest_points(const Bend& w, vec3 p, std::array<vec3, 4>& out);

// The turn at each end of the range, worked out once per bend for the hot loop.
struct BendEnds {
  double cos_min = 1, sin_min = 0, cos_max = 1, sin_max = 0;
};
BendEnds bend_ends(const Bend& w);
// With `keep`, only the preimages inside it (the child's bounds: the rest are culled),
// and no angle (an atan2) worked out where none of the arc's can be inside.
int bend_preimages(const Bend& w, const BendEnds& ends, vec3 p, std::array<vec3, 4>& out, const Box* keep = nullptr);
vec3 to_world(const Bend& w, vec3 p);        // Barr's forward bend: rest space -> bent space
Box world_bounds(const Bend& w, const Box& child);
// A box holding every rest point that the bend carries into the world box: it keeps x.
Box rest_region(const Bend& w, const Box& world);
// The least factor by which to_world scales lengths (for the mesher's sizing).
double length_scale(const Bend& w);
void write_params(const Bend& w, ParamWriter& out);

// A bend with its ends worked out, as the flat evaluator keeps it.
struct PreparedBend {
  Bend bend;
  BendEnds ends;
};
inline PreparedBend prepare(const Bend& w) { return {w, bend_ends(w)}; }
inline Box rest_region(const PreparedBend& w, const Box& world) { return rest_region(w.bend, world); }

// The bent child's field: the largest over p's rest points (see bend_preimages).
template <FieldValue S, typename Child>
S field_through(const PreparedBend& w, vec3 p, Child&& child, const Box* keep = nullptr) {
  std::array<vec3, 4> rest;
  const int count = bend_preimages(w.bend, w.ends, p, rest, keep);
  S best{};  // every field is >= 0
  int which = -1;
  for (int i = 0; i < count; ++i) {
    const S s = child(rest[i]);
    if (value_of(s) > value_of(best)) {
      best = s;
      which = i;
    }
  }
  if constexpr (kWithGradient<S>)
    if (which >= 0) best.gradient = glm::transpose(inverse_jacobian(w.bend, rest[which])) * best.gradient;
  return best;
}
template <FieldValue S, typename Child>
S field_through(const Bend& w, vec3 p, Child&& child, const Box* keep = nullptr) {
  return field_through<S>(prepare(w), p, child, keep);
}

}  // namespace reef
