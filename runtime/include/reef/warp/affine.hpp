#pragma once
#include "reef/warp/warp.hpp"

namespace reef {

// Moves its child by the matrix `forward` (translate, rotate, scale).
struct Affine {
  static constexpr KindInfo info{"affine", 64, KindRole::warp};
  // A spec never writes it as a node of its own but as a node's `transform`, which the
  // compiler reads: it has no spec description, parameters nor builder.
  static constexpr bool written_as_transform = true;
  mat4 forward{1.0};
  mat4 inverse{1.0};  // kept beside forward so evaluation never inverts

  static Affine from_matrix(const mat4& m);
  static Affine compose(vec3 translate, vec3 rotate_degrees_xyz, vec3 scale);
};

// Inline: the field walk asks it for every point, and mostly only for its point.
inline WarpedPoint to_rest(const Affine& w, vec3 p) { return {vec3(w.inverse * glm::dvec4(p, 1.0)), mat3(w.inverse)}; }
inline vec3 to_world(const Affine& w, vec3 p) { return vec3(w.forward * glm::dvec4(p, 1.0)); }
inline vec3 direction_to_world(const Affine& w, vec3 /*p*/, vec3 d) {
  return d == vec3(0.0) ? d : glm::normalize(mat3(w.forward) * d);
}
Box world_bounds(const Affine& w, const Box& child);
// A box holding every rest point that the warp carries into the world box.
Box rest_region(const Affine& w, const Box& world);
// The least factor by which to_world scales lengths (for the mesher's sizing).
double length_scale(const Affine& w);
void write_params(const Affine& w, ParamWriter& out);
double jacobian_bound(const Affine& w);

}  // namespace reef
