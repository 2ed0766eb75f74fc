#include "reef/compiler/lower/lower.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <map>
#include <set>

#include "reef/compiler/lower/access.hpp"
#include "reef/compiler/lower/colour_pattern.hpp"
#include "reef/compiler/lower/context.hpp"
#include "reef/compiler/lower/pattern.hpp"
#include "reef/eval/features.hpp"
#include "reef/compiler/lower/node_reader.hpp"
#include "reef/compiler/lower/creatures.hpp"
#include "reef/compiler/lower/settings.hpp"
#include "reef/compiler/lower/bed.hpp"

namespace reef::compiler {

namespace {

std::vector<NodeId> lower_children(LowerContext& cx, const Value& v, const std::string& ptr) {
  std::vector<NodeId> out;
  const Value& list = member(v, "children");
  for (std::size_t i = 0; i < list.items.size(); ++i)
    out.push_back(lower_node(cx, list.items[i], pointer_append(pointer_append(ptr, "children"), i)));
  return out;
}

// A raw node of kind T: built by the kind's own builder, then its children (from its
// role), then a warp's check that it stays invertible over what it deforms.
template <SpecKind T>
NodeId lower_kind(LowerContext& cx, const Value& v, const std::string& ptr) {
  SpecNodeReader raw(cx.diagnostics, v, ptr, T::params);
  Node node{build(std::type_identity<T>{}, raw), {}, {}, {}, {}, text(v, "name"), ptr, {}, {}};
  if constexpr (T::info.role == KindRole::combiner) node.children = lower_children(cx, v, ptr);
  if constexpr (T::info.role == KindRole::warp)
    node.children = {lower_node(cx, member(v, "child"), pointer_append(ptr, "child"))};
  if constexpr (T::info.role == KindRole::primitive) ++cx.primitives;
  const NodeId id = cx.tree.add(std::move(node));
  cx.tree.finalise(id);
  if constexpr (T::info.role == KindRole::warp) {
    const Node& n = cx.tree.node(id);
    check_child(std::get<T>(n.data), cx.tree.node(n.children[0]).bounds, raw);
  }
  return id;
}

using LowerKind = NodeId (*)(LowerContext&, const Value&, const std::string&);

template <typename T>
constexpr LowerKind lowering_of() {
  if constexpr (SpecKind<T>) return &lower_kind<T>;
  else return nullptr;
}

// The lowering of the spec kind named `kind`; none when no kind a spec writes has that name.
template <typename... T>
LowerKind lowering_of(std::type_identity<std::variant<T...>>, std::string_view kind) {
  LowerKind out = nullptr;
  ((T::info.name == kind ? (void)(out = lowering_of<T>()) : void()), ...);
  return out;
}

NodeId lower_raw(LowerContext& cx, const Value& v, const std::string& ptr, const std::string& kind) {
  // The schema lets every raw node say `pieces`; only a scene item's mesh has pieces to count.
  if (has(v, "pieces") && ptr.find('/', std::string("/scene/").size()) != std::string::npos) {
    const Value& at = member(v, "pieces");
    cx.diagnostics
        .error(DiagnosticCode::semantic, at.position, pointer_append(ptr, "pieces"),
               "'pieces' belongs on a scene item: it counts the separate pieces the whole item meshes to, "
               "not those of one node within it")
        .token = at.is_written_scalar();
  }
  const LowerKind lower = lowering_of(std::type_identity<NodeData>{}, kind);
  if (!lower) throw std::logic_error("the schema let through the node kind '" + kind + "', which no node kind builds");
  return lower(cx, v, ptr);
}

// Whether the node's data has an axis a banded pattern can run along.
bool has_axis(const NodeData& data) {
  return std::visit([](const auto& x) { return requires { { axis_parameter(x, vec3{}) } -> std::same_as<double>; }; }, data);
}

// The node's `mottle` or `bands`, on the node itself (in its space, before its transform).
void set_colour_pattern(LowerContext& cx, const Value& v, const std::string& ptr, NodeId id) {
  if (has(v, "mottle") && has(v, "bands")) {
    cx.diagnostics.error(DiagnosticCode::semantic, member(v, "bands").position, pointer_append(ptr, "bands"),
                         "a node takes one colour pattern: expected mottle or bands, not both");
    return;
  }
  if ((has(v, "mottle") || has(v, "bands")) && has(v, "colour")) {
    const char* key = has(v, "mottle") ? "mottle" : "bands";
    cx.diagnostics.error(DiagnosticCode::semantic, member(v, key).position, pointer_append(ptr, key),
                         std::string("a node takes a colour or a colour pattern: expected colour or ") + key +
                             ", not both (the pattern has its own base colour)");
    return;
  }
  if (has(v, "bands") && !has_axis(cx.tree.node(id).data)) {
    cx.diagnostics.error(DiagnosticCode::semantic, member(v, "bands").position, pointer_append(ptr, "bands"),
                         "bands run across a primitive's axis: expected them on a segment, cone or cylinder, found a " +
                             text(v, "kind"));
    return;
  }
  if (auto pattern = read_colour_pattern(v, ptr, cx.seed)) cx.tree.node(id).pattern = std::move(*pattern);
}

Affine transform_of(const Value& t) {
  const Value& scale = member(t, "scale");
  vec3 s(1.0);
  if (scale.is_number()) s = vec3(scale.number);
  else if (scale.type == Value::Type::sequence && scale.items.size() == 3)
    s = {scale.items[0].number, scale.items[1].number, scale.items[2].number};
  return Affine::compose(vector3(t, "translate"), vector3(t, "rotate"), s);
}

// How far apart two boxes are (0 when they overlap).
double gap_between(const Box& a, const Box& b) {
  const vec3 d = glm::max(vec3(0.0), glm::max(a.lo - b.hi, b.lo - a.hi));
  return glm::length(d);
}

// Why two items cannot be in contact because of a bed, or nothing: a bed places its
// instances clear of each other, one resting on its substrate touches it at a point, and
// a pressed one already yields to it.
std::string bed_contact_error(const SceneItem& a, const SceneItem& b) {
  if (!a.bed.empty() && a.bed == b.bed)
    return "the items '" + a.name + "' and '" + b.name + "' are instances of the bed '" + a.bed + "', which places " +
           "them clear of each other: they never touch, so a contact changes nothing; expected an item outside the bed "
           "on one side";
  for (const auto& [on, under] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    if (on->bed.empty() || on->substrate != under->name) continue;
    if (on->pressed)
      return "'" + on->name + "' is pressed into its substrate '" + under->name + "' already (its species' press): " +
             "expected no contact between them";
    return "'" + on->name + "' rests on its substrate '" + under->name + "', touching it at a point, so a contact " +
           "changes nothing: expected `press` on its species in the bed, which sets each instance into the " +
           "substrate and makes it yield to it";
  }
  return {};
}

// The spec's `contact`: each item in contact becomes its own field pressed by its
// partners' undeformed fields, so both sides meet on one surface and keep their meshes.
void press_contacts(const Value& spec, CompiledSpec& out, Diagnostics& diagnostics) {
  const Value& contacts = member(spec, "contact");
  if (contacts.items.empty()) return;
  std::map<std::string, std::size_t> index;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < out.items.size(); ++i) {
    index[out.items[i].name] = i;
    names.push_back(out.items[i].name);
  }
  std::vector<std::vector<std::size_t>> partners(out.items.size());
  std::vector<std::vector<std::size_t>> firm_against(out.items.size());  // the firm items a soft one yields to
  std::vector<double> bands(out.items.size(), -1.0);
  std::set<std::pair<std::size_t, std::size_t>> seen;
  for (std::size_t k = 0; k < contacts.items.size(); ++k) {
    const Value& entry = contacts.items[k];
    const std::string ptr = pointer_append(pointer_append("/contact", k), "between");
    const Value& between = member(entry, "between");
    std::size_t side[2] = {0, 0};
    bool known = true;
    for (std::size_t j = 0; j < 2; ++j) {
      const Value& name = between.items[j];
      const auto it = index.find(name.text);
      if (it != index.end()) {
        side[j] = it->second;
        continue;
      }
      known = false;
      const std::string near = closest_match(name.text, names);
      std::string listed;
      for (std::size_t n = 0; n < names.size(); ++n) listed += (n ? ", '" : "'") + names[n] + "'";
      diagnostics.error(DiagnosticCode::unknown_name, name.position, pointer_append(ptr, j),
                        "no scene item is named '" + name.text + "': expected one of " + listed,
                        near.empty() ? std::string() : "did you mean '" + near + "'?")
          .token = name.is_written_scalar();  // the caret (and an editor) underlines the whole name
    }
    if (!known) continue;
    if (side[0] == side[1]) {
      diagnostics.error(DiagnosticCode::semantic, between.items[1].position, pointer_append(ptr, 1),
                        "the item '" + between.items[1].text + "' cannot be in contact with itself: expected two different scene items");
      continue;
    }
    if (const std::string why = bed_contact_error(out.items[side[0]], out.items[side[1]]); !why.empty()) {
      diagnostics.error(DiagnosticCode::semantic, between.position, ptr, why);
      continue;
    }
    const Box& a = out.tree.node(out.items[side[0]].root).bounds;
    const Box& b = out.tree.node(out.items[side[1]].root).bounds;
    if (!a.empty() && !b.empty() && a.intersected(b).empty()) {
      diagnostics.error(DiagnosticCode::semantic, between.position, ptr,
                        "the items '" + between.items[0].text + "' and '" + between.items[1].text +
                            "' cannot reach each other: their fields' supports are " + format_number(gap_between(a, b)) +
                            " apart, expected them to overlap where they touch");
      continue;
    }
    if (!seen.insert(std::minmax(side[0], side[1])).second) {
      diagnostics.error(DiagnosticCode::semantic, between.position, ptr,
                        "the items '" + between.items[0].text + "' and '" + between.items[1].text +
                            "' are already in contact: expected each pair once");
      continue;
    }
    // A firm side keeps its shape; the other yields to it (and is not part of the band's pairing).
    if (const Value* firm = entry.find("firm")) {
      const std::string fptr = pointer_append(pointer_append("/contact", k), "firm");
      if (firm->text != between.items[0].text && firm->text != between.items[1].text) {
        diagnostics.error(DiagnosticCode::semantic, firm->position, fptr,
                          "the firm item '" + firm->text + "' is not in this contact: expected '" + between.items[0].text +
                              "' or '" + between.items[1].text + "'")
            .token = firm->is_written_scalar();
        continue;
      }
      const std::size_t hard = firm->text == between.items[0].text ? side[0] : side[1];
      firm_against[hard == side[0] ? side[1] : side[0]].push_back(hard);
      continue;
    }
    const double band = number(entry, "band", 0.2);
    for (std::size_t j = 0; j < 2; ++j) {
      const std::size_t item = side[j];
      if (bands[item] >= 0 && bands[item] != band)
        diagnostics.error(DiagnosticCode::semantic, member(entry, "band").position, pointer_append(pointer_append("/contact", k), "band"),
                          "the item '" + out.items[item].name + "' is already in contact with band " + format_number(bands[item]) +
                              ": expected one band for all of an item's contacts");
      bands[item] = band;
      partners[item].push_back(side[1 - j]);
    }
  }
  std::vector<NodeId> undeformed;
  for (const SceneItem& item : out.items) undeformed.push_back(item.root);
  for (std::size_t i = 0; i < out.items.size(); ++i) {
    if (partners[i].empty()) continue;
    Node pressed;
    pressed.data = PreciseContact{bands[i], true};
    pressed.children = {undeformed[i]};
    for (std::size_t p : partners[i]) pressed.children.push_back(undeformed[p]);
    pressed.origin = "/contact";
    out.items[i].root = out.tree.add(std::move(pressed));
    out.tree.finalise(out.items[i].root);
  }
  // A soft item yields to each firm one: its surface is the firm item's own where they
  // overlap (soft minus firm), so the firm mesh needs no pits where the soft one presses.
  for (std::size_t i = 0; i < out.items.size(); ++i)
    for (std::size_t f : firm_against[i]) {
      Node yielded;
      yielded.data = Difference{};
      yielded.children = {out.items[i].root, undeformed[f]};
      yielded.origin = "/contact";
      out.items[i].root = out.tree.add(std::move(yielded));
      out.tree.finalise(out.items[i].root);
    }
}

}  // namespace

NodeId lower_node(LowerContext& cx, const Value& v, const std::string& ptr) {
  const std::string kind = text(v, "kind");
  const CreatureEntry* creature = find_creature(kind);
  NodeId id = creature           ? creature->lower(cx, v, ptr)
              : is_pattern(kind) ? lower_pattern(cx, v, ptr, kind)
                                 : lower_raw(cx, v, ptr, kind);
  if (const Value* colour = v.find("colour")) {
    if (const auto c = colour_from_hex(colour->text)) cx.tree.node(id).colour = *c;
  }
  if (const Value* material = v.find("material")) cx.tree.node(id).material = read_material(*material);
  set_colour_pattern(cx, v, ptr, id);
  if (const Value* t = v.find("transform")) {
    Node wrap;
    wrap.data = transform_of(*t);
    wrap.children = {id};
    wrap.origin = pointer_append(ptr, "transform");
    id = cx.tree.add(std::move(wrap));
    cx.tree.finalise(id);
  }
  if (cx.primitives > cx.limits.max_primitives && !cx.limit_reported) {
    cx.diagnostics.error(DiagnosticCode::limit, v.position, ptr,
                         "the model has more than " + std::to_string(cx.limits.max_primitives) + " primitives");
    cx.limit_reported = true;
  }
  return id;
}

std::optional<CompiledSpec> lower_spec(const Value& spec, Diagnostics& diagnostics, const LowerLimits& limits) {
  CompiledSpec out;
  const Settings settings = read_settings(spec, diagnostics);
  out.units = settings.units;
  out.seed = settings.seed;
  out.tree.metres_per_unit = out.units == "mm" ? 0.001 : out.units == "m" ? 1.0 : 0.01;
  const MeshSettings& mesh = settings.mesh;
  out.preset = mesh.quality;
  out.quality = quality_for(out.preset);
  out.quality.surface_error = mesh.surface_error.value_or(out.quality.surface_error);
  out.quality.facet_size = mesh.facet_size.value_or(out.quality.facet_size);
  out.quality.facet_angle = mesh.facet_angle.value_or(out.quality.facet_angle);
  out.max_triangles = mesh.max_triangles;
  out.bounds = mesh.bounds;
  out.transmission = settings.output.transmission;
  out.roughness = settings.output.roughness;

  const std::size_t errors_before = diagnostics.list().size();
  LowerContext cx{out.tree, diagnostics, out.seed, 0, limits, false};
  const Value& scene = member(spec, "scene");
  std::set<std::string> names;
  // The items the scene writes first, then each bed on them: a bed's instances take its
  // place in the list.
  std::vector<std::vector<SceneItem>> placed(scene.items.size());
  std::vector<SceneItem> written;
  std::size_t total_primitives = 0;
  const auto count_primitives = [&](const Value& item, const std::string& ptr) {
    total_primitives += cx.primitives;
    cx.primitives = 0;
    if (total_primitives > limits.max_scene_primitives && !cx.limit_reported) {
      diagnostics.error(DiagnosticCode::limit, item.position, ptr,
                        "the scene has more than " + std::to_string(limits.max_scene_primitives) +
                            " primitives over all its items");
      cx.limit_reported = true;
    }
  };
  for (std::size_t i = 0; i < scene.items.size(); ++i) {
    const Value& item = scene.items[i];
    const std::string ptr = pointer_append("/scene", i);
    SceneItem si;
    si.kind = text(item, "kind");
    si.name = text(item, "name", si.kind + "_" + std::to_string(i));
    si.pointer = ptr;
    si.position = item.position;
    si.creature = find_creature(si.kind) != nullptr;
    // The schema allows a creature only `pieces: 1`; a raw item without it may have any number.
    if (si.creature) si.pieces = 1;
    else if (const Value* p = item.find("pieces"); p && p->is_number()) si.pieces = static_cast<std::size_t>(p->number);
    if (!names.insert(si.name).second)
      diagnostics
          .error(DiagnosticCode::duplicate_name, member(item, "name").position, pointer_append(ptr, "name"),
                 "two scene items are named '" + si.name + "'", "glTF node names should be unique")
          .token = member(item, "name").is_written_scalar();
    if (is_bed(si.kind)) continue;
    cx.primitives = 0;
    si.root = lower_node(cx, item, ptr);
    count_primitives(item, ptr);
    placed[i] = {si};
    written.push_back(si);
  }
  const auto failed_so_far = [&] {
    for (std::size_t i = errors_before; i < diagnostics.list().size(); ++i)
      if (diagnostics.list()[i].severity == Severity::error) return true;
    return false;
  };
  std::size_t items = written.size();
  for (std::size_t i = 0; i < scene.items.size(); ++i) {
    const Value& item = scene.items[i];
    // A bed on items that failed to lower would only repeat their errors.
    if (!is_bed(text(item, "kind")) || failed_so_far()) continue;
    const std::string ptr = pointer_append("/scene", i);
    cx.primitives = 0;
    placed[i] = expand_bed(cx, item, ptr, text(item, "name"), written, limits.max_items - std::min(items, limits.max_items));
    items += placed[i].size();
    count_primitives(item, ptr);
  }
  std::vector<NodeId> roots;
  for (const std::vector<SceneItem>& slot : placed)
    for (const SceneItem& si : slot) {
      // A pressed instance's own features, not its substrate's beside them.
      roots.push_back(si.pressed ? out.tree.node(si.root).children[0] : si.root);
      out.items.push_back(si);
    }
  press_contacts(spec, out, diagnostics);
  // From each item's own root: a contact's node has its partners under it too.
  for (std::size_t i = 0; i < out.items.size(); ++i)
    for (NodeFeature& f : features_in_world(out.tree, roots[i])) out.features.push_back({std::move(f), out.items[i].name});
  roots.clear();
  for (const SceneItem& item : out.items) roots.push_back(item.root);
  Node top;
  top.data = Union{};
  top.children = roots;
  top.origin = "/scene";
  out.tree.set_root(out.tree.add(std::move(top)));
  out.tree.finalise();
  bool failed = false;
  for (std::size_t i = errors_before; i < diagnostics.list().size(); ++i)
    failed = failed || diagnostics.list()[i].severity == Severity::error;
  if (failed) return std::nullopt;
  return out;
}

}  // namespace reef::compiler
