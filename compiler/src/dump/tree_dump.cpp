#include "reef/compiler/dump/tree_dump.hpp"

#include <nlohmann/json.hpp>

namespace reef::compiler {

namespace {

using nlohmann::json;

json vec(vec3 v) { return json::array({v.x, v.y, v.z}); }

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

// Each kind says which parameters its dump has (write_params, beside its code); this
// only says how each type of value is written.
class JsonParams final : public ParamWriter {
 public:
  JsonParams() : stack_{&root_} {}
  json take() { return std::move(root_); }
  void number(std::string_view key, double v) override { at(key) = v; }
  void flag(std::string_view key, bool v) override { at(key) = v; }
  void vector(std::string_view key, vec3 v) override { at(key) = vec(v); }
  void numbers(std::string_view key, std::span<const double> v) override { at(key) = std::vector<double>(v.begin(), v.end()); }
  void name(std::string_view key, std::string_view v) override { at(key) = std::string(v); }
  void matrix_rows(std::string_view key, const mat4& m) override {
    json rows = json::array();
    for (int r = 0; r < 3; ++r) rows.push_back(json::array({m[0][r], m[1][r], m[2][r], m[3][r]}));
    at(key) = rows;
  }
  void index_pairs(std::string_view key, std::span<const std::pair<std::uint32_t, std::uint32_t>> v) override {
    json pairs = json::array();
    for (const auto& [a, b] : v) pairs.push_back(json::array({a, b}));
    at(key) = pairs;
  }
  void index_lists(std::string_view key, std::span<const std::vector<std::uint32_t>> v) override {
    json lists = json::array();
    for (const auto& l : v) lists.push_back(l);
    at(key) = lists;
  }
  void begin_object(std::string_view key) override { stack_.push_back(&(at(key) = json::object())); }
  void end_object() override { stack_.pop_back(); }

 private:
  json& at(std::string_view key) { return (*stack_.back())[std::string(key)]; }
  json root_ = json::object();
  std::vector<json*> stack_;
};

json params_json(const NodeData& data) {
  JsonParams out;
  std::visit([&](const auto& x) { write_params(x, out); }, data);
  return out.take();
}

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
  j["params"] = params_json(n.data);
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

json shape_json(const Tree& tree, NodeId id) {
  const Node& n = tree.node(id);
  json j;
  j["kind_id"] = static_cast<int>(kind_of(n.data));
  j["params"] = params_json(n.data);
  if (n.colour) j["colour"] = colour_json(*n.colour);
  if (n.pattern) j["pattern"] = pattern_json(*n.pattern);
  if (n.material) j["material"] = material_json(*n.material);
  if (!n.children.empty()) {
    json children = json::array();
    for (NodeId c : n.children) children.push_back(shape_json(tree, c));
    j["children"] = children;
  }
  return j;
}

}  // namespace

std::string shape_form(const Tree& tree, NodeId node) { return shape_json(tree, node).dump(); }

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
