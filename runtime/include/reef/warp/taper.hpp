#pragma once
#include "reef/warp/warp.hpp"

namespace reef {

// Taper along y: the visible cross-section is scaled by s(y) = 1 + rate * y, s > 0.
struct Taper {
  static constexpr KindInfo info{"taper", 67, KindRole::warp};
  static constexpr std::string_view description =
      "Taper along y: cross-sections scale by 1 + rate * y.";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "rate", .type = ParamType::number, .description = "Change of scale per unit of height.", .low = ParamLimit{-100}, .high = ParamLimit{100}, .required = true},
  });
  double rate = 0.0;
  double scale_at(double y) const { return 1.0 + rate * y; }
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Taper build(std::type_identity<Taper>, ParamReader& in);
// Whether the warp stays invertible over its child's bounds; reports through `in` when not.
void check_child(const Taper& w, const Box& child, ParamReader& in);

WarpedPoint to_rest(const Taper& w, vec3 p);
vec3 to_world(const Taper& w, vec3 p);
Box world_bounds(const Taper& w, const Box& child);
// A box holding every rest point that the taper carries into the world box: it keeps y.
Box rest_region(const Taper& w, const Box& world);
// The least factor by which to_world scales lengths (for the mesher's sizing).
double length_scale(const Taper& w);
void write_params(const Taper& w, ParamWriter& out);

}  // namespace reef
