#include "reef/compiler/lower/builder.hpp"

#include <cmath>

namespace reef::compiler {

NodeId add_node(Tree& tree, NodeData data, std::vector<NodeId> children, std::string origin) {
  Node n;
  n.data = std::move(data);
  n.children = std::move(children);
  n.origin = std::move(origin);
  const NodeId id = tree.add(std::move(n));
  tree.finalise(id);
  return id;
}

NodeId add_primitive(Tree& tree, NodeData data, std::string origin, std::optional<Pattern> pattern,
                     std::optional<Colour> colour) {
  Node n;
  n.data = std::move(data);
  n.origin = std::move(origin);
  n.pattern = std::move(pattern);
  n.colour = colour;
  const NodeId id = tree.add(std::move(n));
  tree.finalise(id);
  return id;
}

mat4 frame_matrix(vec3 origin, vec3 x_axis, vec3 y_axis, vec3 z_axis) {
  mat4 m(1.0);
  m[0] = glm::dvec4(x_axis, 0);
  m[1] = glm::dvec4(y_axis, 0);
  m[2] = glm::dvec4(z_axis, 0);
  m[3] = glm::dvec4(origin, 1);
  return m;
}

vec3 rotate_about(vec3 v, vec3 axis, double angle) {
  return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) + axis * glm::dot(axis, v) * (1 - std::cos(angle));
}

Mottle mottle(Colour base, Colour blotch, double frequency, double threshold, std::uint64_t seed) {
  Mottle m;
  m.base = base;
  m.blotch = blotch;
  m.outline = blotch;
  m.frequency = frequency;
  m.threshold = threshold;
  m.seed = seed;
  return m;
}

}  // namespace reef::compiler
