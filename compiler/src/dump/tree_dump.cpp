#include "reef/compiler/dump/tree_dump.hpp"

#include <nlohmann/json.hpp>

namespace reef::compiler {

namespace {

using nlohmann::json;

json vec(vec3 v) { return json::array({v.x, v.y, v.z}); }

json shape(const SkeletalShape& s) {
  return {{"kernel", std::string(kernel_name(s.kernel))}, {"radius", s.radius}, {"support", s.support()}};
}

json colour_json(const Colour& c) { return colour_to_hex(c); }

json pattern_json(const Pattern& p) {
  if (const auto* b = std::get_if<Bands>(&p)) {
    json bands = json::array();
    for (const auto& band : b->bands)
      bands.push_back({{"centre", band.centre}, {"half_width", band.half_width}, {"colour", colour_json(band.colour)}});
    return {{"type", "bands"}, {"base", colour_json(b->base)}, {"bands", bands}};
  }
  const Mottle& m = std::get<Mottle>(p);
  return {{"type", "mottle"}, {"base", colour_json(m.base)}, {"blotch", colour_json(m.blotch)},
          {"outline", colour_json(m.outline)}, {"frequency", m.frequency}, {"threshold", m.threshold},
          {"outline_width", m.outline_width}, {"seed", m.seed}};
}

json material_json(const Material& m) {
  json j = {{"name", m.name}, {"transmission", m.transmission}, {"thickness", m.thickness}, {"ior", m.ior}};
  if (m.roughness) j["roughness"] = *m.roughness;
  if (m.attenuation_colour) j["attenuation_colour"] = colour_json(*m.attenuation_colour);
  if (m.attenuation_distance) j["attenuation_distance"] = *m.attenuation_distance;
  return j;
}

json matrix(const mat4& m) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(json::array({m[0][r], m[1][r], m[2][r], m[3][r]}));
  return rows;
}

struct Params {
  json operator()(const Point& x) const { return {{"centre", vec(x.centre)}, {"shape", shape(x.shape)}}; }
  json operator()(const Segment& x) const { return {{"a", vec(x.a)}, {"b", vec(x.b)}, {"shape", shape(x.shape)}}; }
  json operator()(const Cone& x) const {
    return {{"a", vec(x.a)}, {"b", vec(x.b)}, {"radius_a", x.radius_a}, {"radius_b", x.radius_b},
            {"kernel", std::string(kernel_name(x.kernel))}, {"support", x.effective_support()}};
  }
  json operator()(const Circle& x) const {
    return {{"centre", vec(x.centre)}, {"normal", vec(x.normal)}, {"ring_radius", x.ring_radius}, {"shape", shape(x.shape)}};
  }
  json operator()(const Disk& x) const {
    return {{"centre", vec(x.centre)}, {"normal", vec(x.normal)}, {"disk_radius", x.disk_radius}, {"shape", shape(x.shape)}};
  }
  json operator()(const Cylinder& x) const {
    return {{"base", vec(x.base)}, {"axis", vec(x.axis)}, {"skeleton_radius", x.skeleton_radius}, {"height", x.height},
            {"shape", shape(x.shape)}};
  }
  json operator()(const Sum&) const { return json::object(); }
  json operator()(const RicciBlend& x) const { return {{"exponent", x.exponent}}; }
  json operator()(const Union&) const { return json::object(); }
  json operator()(const Intersection&) const { return json::object(); }
  json operator()(const Difference&) const { return json::object(); }
  json operator()(const ControlledBlend& x) const {
    json edges = json::array();
    for (const auto& [a, b] : x.edges) edges.push_back(json::array({a, b}));
    json groups = json::array();
    for (const auto& g : x.groups) groups.push_back(g);
    return {{"edges", edges}, {"groups", groups}};
  }
  json operator()(const PreciseContact& x) const {
    if (!x.deform_first) return {{"band", x.band}};
    return {{"band", x.band}, {"deform_first", true}};
  }
  json operator()(const Affine& x) const { return {{"matrix", matrix(x.forward)}}; }
  json operator()(const Bend& x) const {
    return {{"rate", x.rate}, {"centre", x.centre}, {"range", json::array({x.range_min, x.range_max})}};
  }
  json operator()(const Twist& x) const { return {{"rate", x.rate}}; }
  json operator()(const Taper& x) const { return {{"rate", x.rate}}; }
  json operator()(const std::monostate&) const { return json::object(); }
};

// Ids name the scene item, not its place in the scene list, so adding, removing or moving
// another item leaves them alone; "from" keeps the exact spec pointer for tracing.
struct IdScheme {
  std::string pointer;  // the item's "/scene/N"
  std::string name;
  std::string id_of(const std::string& origin) const {
    if (origin.compare(0, pointer.size(), pointer) == 0 &&
        (origin.size() == pointer.size() || origin[pointer.size()] == '/'))
      return name + origin.substr(pointer.size());
    return origin;
  }
};

json node_json(const Tree& tree, NodeId id, const IdScheme& ids) {
  const Node& n = tree.node(id);
  const NodeKind kind = kind_of(n.data);
  json j;
  j["id"] = ids.id_of(n.origin);
  j["from"] = n.origin;
  j["kind"] = std::string(kind_name(kind));
  j["kind_id"] = static_cast<int>(kind);
  j["params"] = std::visit(Params{}, n.data);
  if (!n.name.empty()) j["name"] = n.name;
  if (n.colour) j["colour"] = colour_json(*n.colour);
  if (n.pattern) j["pattern"] = pattern_json(*n.pattern);
  if (n.material) j["material"] = material_json(*n.material);
  if (!n.bounds.empty()) j["bounds"] = {{"min", vec(n.bounds.lo)}, {"max", vec(n.bounds.hi)}};
  if (!n.children.empty()) {
    json children = json::array();
    for (NodeId c : n.children) children.push_back(node_json(tree, c, ids));
    j["children"] = children;
  }
  return j;
}

}  // namespace

std::string dump_tree(const CompiledSpec& spec) {
  json j;
  j["format"] = "reef-tree";
  j["format_version"] = 1;
  j["units"] = spec.units;
  j["seed"] = spec.seed;
  j["primitives"] = spec.tree.primitive_count();
  json items = json::array();
  for (const SceneItem& item : spec.items)
    items.push_back({{"name", item.name}, {"kind", item.kind}, {"pointer", item.pointer}, {"root", node_json(spec.tree, item.root, IdScheme{item.pointer, item.name})}});
  j["items"] = items;
  return j.dump(1) + "\n";
}

std::string dump_item(const CompiledSpec& spec, std::size_t i) {
  const SceneItem& item = spec.items.at(i);
  return json{{"name", item.name}, {"kind", item.kind}, {"pointer", item.pointer},
              {"root", node_json(spec.tree, item.root, IdScheme{item.pointer, item.name})}}
             .dump();
}

}  // namespace reef::compiler
