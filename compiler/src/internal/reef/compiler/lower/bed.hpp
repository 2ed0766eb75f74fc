#pragma once
// The bed (kind: bed): a scene item that expands, at lowering, into ordinary scene items,
// one per creature, placed without overlap on another item's surface (bed.cpp).
#include <string>
#include <string_view>
#include <vector>

#include "reef/compiler/lower/context.hpp"

namespace reef::compiler {

inline bool is_bed(std::string_view kind) { return kind == "bed"; }

// The bed at `ptr` (schema-filled) as scene items named NAME/SPECIES/INDEX, on one of the
// `written` items (those the scene writes, beds left out). `room` is how many more items
// the scene may have. Errors are reported at the bed's keys; none are items then.
std::vector<SceneItem> expand_bed(LowerContext& cx, const Value& v, const std::string& ptr, const std::string& name,
                                  const std::vector<SceneItem>& written, std::size_t room);

// An instance's footprint in its own frame: a sphere about its box's centre that holds its
// whole surface, from the skeletons, radii and supports of its primitives through its
// operators and transforms (bed.cpp's reach).
struct Footprint {
  vec3 centre{0.0};
  double radius = 0;
};
Footprint footprint(const Tree& tree, NodeId id);

// The area of the surface of `id`'s field whose normal is within `max_slope` degrees of +y,
// and the triangles of its piecewise-linear approximation (marching tetrahedra on a grid of
// `cells` cells along the box's longest side): for tests and the bed's darts.
struct SurfaceTriangle {
  vec3 a, b, c;
  double area;
  double slope;  // degrees between the field's outward normal at the centroid and +y
};
std::vector<SurfaceTriangle> surface_triangles(const Tree& tree, NodeId id, int cells);
double surface_area(const std::vector<SurfaceTriangle>& triangles, double max_slope);

}  // namespace reef::compiler
