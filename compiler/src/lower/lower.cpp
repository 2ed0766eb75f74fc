#include "reef/compiler/lower/lower.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <map>
#include <set>

#include "reef/compiler/lower/access.hpp"
#include "reef/compiler/lower/context.hpp"
#include "reef/compiler/lower/pattern.hpp"
#include "reef/eval/features.hpp"
#include "registry.hpp"

namespace reef::compiler {

namespace {

Kernel kernel_of(const Value& v) { return kernel_from_name(text(v, "kernel", "wyvill")).value_or(Kernel::wyvill); }

SkeletalShape shape_of(const Value& v, double radius) { return {kernel_of(v), radius}; }

std::vector<NodeId> lower_children(LowerContext& cx, const Value& v, const std::string& ptr) {
  std::vector<NodeId> out;
  const Value& list = member(v, "children");
  for (std::size_t i = 0; i < list.items.size(); ++i)
    out.push_back(lower_node(cx, list.items[i], pointer_append(pointer_append(ptr, "children"), i)));
  return out;
}

// A raw node of the spec, as each kind's builder reads it.
struct RawSpec {
  LowerContext& cx;
  const Value& v;
  const std::string& ptr;
  void semantic(const std::string& key, const std::string& message) const {
    const Value& at = member(v, key);
    cx.diagnostics.error(DiagnosticCode::semantic, at.position, pointer_append(ptr, key), message).token = at.is_written_scalar();
  }
};

// One builder per kind (overloaded on the kind's type): a kind without one does not
// compile, as build_kind below asks every kind in NodeData for its own.
Point build(std::type_identity<Point>, const RawSpec& r) {
  return Point{vector3(r.v, "centre"), shape_of(r.v, number(r.v, "radius"))};
}

Segment build(std::type_identity<Segment>, const RawSpec& r) {
  return Segment{vector3(r.v, "a"), vector3(r.v, "b"), shape_of(r.v, number(r.v, "radius"))};
}

Cone build(std::type_identity<Cone>, const RawSpec& r) {
  const Value& v = r.v;
  Cone c{vector3(v, "a"), vector3(v, "b"), number(v, "radius_a"), number(v, "radius_b"), kernel_of(v), number(v, "support")};
  if (glm::length(c.b - c.a) <= std::abs(c.radius_a - c.radius_b))
    r.semantic("b", "the cone's end spheres lie one inside the other: its length must exceed the difference of its radii");
  if (c.support > 0 && c.support * kernel_iso_fraction(c.kernel) < std::max(c.radius_a, c.radius_b)) {
    // Rounded up, so that the number printed is itself enough.
    const double needed = std::max(c.radius_a, c.radius_b) / kernel_iso_fraction(c.kernel);
    const double step = std::pow(10.0, std::floor(std::log10(needed)) - 3);
    r.semantic("support", "found support " + format_number(c.support) + ", too small for the cone's radii: expected at least " +
                              format_number(std::ceil(needed / step) * step) + " (the larger radius " +
                              format_number(std::max(c.radius_a, c.radius_b)) + " / " +
                              format_number(kernel_iso_fraction(c.kernel)) + ")");
  }
  return c;
}

Circle build(std::type_identity<Circle>, const RawSpec& r) {
  const Value& v = r.v;
  return Circle{vector3(v, "centre", {0, 0, 0}), vector3(v, "normal", {0, 1, 0}), number(v, "ring_radius"),
                shape_of(v, number(v, "radius"))};
}

Disk build(std::type_identity<Disk>, const RawSpec& r) {
  const Value& v = r.v;
  const double radius = number(v, "radius"), thickness = number(v, "thickness");
  if (thickness / 2 >= radius)
    r.semantic("thickness", "the disk is thicker than it is wide: found thickness " + format_number(thickness) +
                                ", expected below 2 x radius = " + format_number(2 * radius));
  return Disk{vector3(v, "centre"), vector3(v, "normal", {0, 1, 0}), std::max(0.0, radius - thickness / 2),
              shape_of(v, thickness / 2)};
}

Cylinder build(std::type_identity<Cylinder>, const RawSpec& r) {
  const Value& v = r.v;
  const double h = number(v, "height"), radius = number(v, "radius"), round = number(v, "rounding");
  if (round >= radius)
    r.semantic("rounding", "found rounding " + format_number(round) + ", expected less than the radius " + format_number(radius));
  if (2 * round > h)
    r.semantic("rounding", "found rounding " + format_number(round) + ", expected at most half the height " + format_number(h) +
                               " (" + format_number(h / 2) + ")");
  const vec3 axis = glm::length(vector3(v, "axis", {0, 1, 0})) > 0 ? glm::normalize(vector3(v, "axis", {0, 1, 0})) : vec3(0, 1, 0);
  return Cylinder{vector3(v, "base") + round * axis, axis, std::max(0.0, radius - round), std::max(0.0, h - 2 * round),
                  shape_of(v, round)};
}

Sum build(std::type_identity<Sum>, const RawSpec&) { return {}; }
RicciBlend build(std::type_identity<RicciBlend>, const RawSpec& r) { return RicciBlend{number(r.v, "exponent", 2.0)}; }
Union build(std::type_identity<Union>, const RawSpec&) { return {}; }
Intersection build(std::type_identity<Intersection>, const RawSpec&) { return {}; }
Difference build(std::type_identity<Difference>, const RawSpec&) { return {}; }

ControlledBlend build(std::type_identity<ControlledBlend>, const RawSpec& r) {
  ControlledBlend cb;
  const Value& edges = member(r.v, "edges");
  const std::size_t n = member(r.v, "children").items.size();
  for (std::size_t i = 0; i < edges.items.size(); ++i) {
    const Value& e = edges.items[i];
    // From .number (6.0 is an integer too), held below 2^32 so that a huge index stays out of range.
    const auto child_index = [](const Value& x) { return static_cast<std::uint32_t>(std::min(x.number, 4294967295.0)); };
    const std::uint32_t a = child_index(e.items[0]), b = child_index(e.items[1]);
    const std::string ep = pointer_append(pointer_append(r.ptr, "edges"), i);
    if (a >= n || b >= n)
      r.cx.diagnostics.error(DiagnosticCode::unknown_name, e.position, ep,
                             "the edge names child " + std::to_string(std::max(a, b)) + " but there are only " +
                                 std::to_string(n) + " children (numbered from 0)");
    else if (a == b)
      r.cx.diagnostics.error(DiagnosticCode::semantic, e.position, ep, "an edge must join two different children");
    cb.edges.emplace_back(a, b);
  }
  if (!cb.prepare(n))
    r.cx.diagnostics.error(DiagnosticCode::limit, member(r.v, "edges").position, pointer_append(r.ptr, "edges"),
                           "the blend graph has more than " + std::to_string(ControlledBlend::kMaxGroups) +
                               " groups of mutually neighbouring children: expected a sparser graph");
  return cb;
}

PreciseContact build(std::type_identity<PreciseContact>, const RawSpec& r) { return PreciseContact{number(r.v, "band", 0.2)}; }

Affine transform_of(const Value& t);
// A spec writes an affine map as a node's `transform`, not as a node of its own.
Affine build(std::type_identity<Affine>, const RawSpec& r) { return transform_of(r.v); }

Bend build(std::type_identity<Bend>, const RawSpec& r) {
  const std::vector<double> range = numbers(r.v, "range");
  const double angle = number(r.v, "angle") * kPi / 180.0;
  if (range.size() == 2 && range[1] <= range[0]) r.semantic("range", "the range's low end must be below its high end");
  Bend b;
  if (range.size() == 2 && range[1] > range[0]) b = Bend{angle / (range[1] - range[0]), range[0], range[0], range[1]};
  if (!std::isfinite(b.rate)) {  // a range too short for any double rate (1e-320 wide)
    r.semantic("range", "the range is too short to bend over: its high end must exceed its low end by more");
    b = Bend{};
  }
  return b;
}

Twist build(std::type_identity<Twist>, const RawSpec& r) { return Twist{number(r.v, "rate") * kPi / 180.0}; }
Taper build(std::type_identity<Taper>, const RawSpec& r) { return Taper{number(r.v, "rate")}; }

// The kind named `kind` built by its own builder; none when no kind has that name.
template <typename... T>
std::optional<NodeData> build_kind(std::type_identity<std::variant<T...>>, std::string_view kind, const RawSpec& r) {
  std::optional<NodeData> out;
  ((T::info.name == kind ? (void)(out.emplace(build(std::type_identity<T>{}, r))) : void()), ...);
  return out;
}

NodeId lower_raw(LowerContext& cx, const Value& v, const std::string& ptr, const std::string& kind) {
  const RawSpec raw{cx, v, ptr};
  // The schema lets every raw node say `pieces`; only a scene item's mesh has pieces to count.
  if (has(v, "pieces") && ptr.find('/', std::string("/scene/").size()) != std::string::npos)
    raw.semantic("pieces", "'pieces' belongs on a scene item: it counts the separate pieces the whole item meshes to, "
                           "not those of one node within it");
  std::optional<NodeData> data = build_kind(std::type_identity<NodeData>{}, kind, raw);
  if (!data) throw std::logic_error("the schema let through the node kind '" + kind + "', which no node kind builds");
  Node node{std::move(*data), {}, {}, {}, {}, text(v, "name"), ptr, {}, {}};
  const KindRole role = role_of(kind_of(node.data));
  if (role == KindRole::combiner) node.children = lower_children(cx, v, ptr);
  if (role == KindRole::warp) node.children = {lower_node(cx, member(v, "child"), pointer_append(ptr, "child"))};
  if (is_primitive(kind_of(node.data))) ++cx.primitives;
  const NodeId id = cx.tree.add(std::move(node));
  cx.tree.finalise(id);
  // Warps must stay invertible over what they deform.
  const Node& n = cx.tree.node(id);
  if (const auto* b = std::get_if<Bend>(&n.data); b && b->rate != 0) {
    const Box child = cx.tree.node(n.children[0]).bounds;
    const double limit = 1.0 / std::abs(b->rate);
    const double reach = b->rate > 0 ? child.hi.z : -child.lo.z;
    if (!child.empty() && reach >= limit)
      raw.semantic("angle", "the bend folds the shape onto itself: over this range its centre of curvature lies " +
                            format_number(limit) + " from the axis, inside the shape (which reaches " + format_number(reach) +
                            "); bend less or over a longer range");
  }
  if (const auto* t = std::get_if<Taper>(&n.data)) {
    const Box child = cx.tree.node(n.children[0]).bounds;
    if (!child.empty() && std::min(t->scale_at(child.lo.y), t->scale_at(child.hi.y)) <= 0.05)
      raw.semantic("rate", "the taper's scale 1 + rate * y falls to zero within the shape: reduce the rate");
  }
  return id;
}

Material material_of(const Value& m) {
  Material out;
  out.name = text(m, "name");
  out.transmission = number(m, "transmission", 0.0);
  out.thickness = number(m, "thickness", 0.0);
  out.ior = number(m, "ior", 1.5);
  if (has(m, "roughness")) out.roughness = number(m, "roughness");
  if (has(m, "attenuation_colour")) out.attenuation_colour = colour_from_hex(text(m, "attenuation_colour"));
  if (has(m, "attenuation_distance")) out.attenuation_distance = number(m, "attenuation_distance");
  return out;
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
                        near.empty() ? std::string() : "did you mean '" + near + "'?");
    }
    if (!known) continue;
    if (side[0] == side[1]) {
      diagnostics.error(DiagnosticCode::semantic, between.items[1].position, pointer_append(ptr, 1),
                        "the item '" + between.items[1].text + "' cannot be in contact with itself: expected two different scene items");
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
  if (const Value* material = v.find("material")) cx.tree.node(id).material = material_of(*material);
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
  out.units = text(spec, "units", "cm");
  out.seed = static_cast<std::uint32_t>(number(spec, "seed", 1));
  out.tree.metres_per_unit = out.units == "mm" ? 0.001 : out.units == "m" ? 1.0 : 0.01;
  const Value& mesh = member(spec, "mesh");
  out.preset = preset_from_name(text(mesh, "quality", "preview")).value_or(QualityPreset::preview);
  out.quality = quality_for(out.preset);
  if (has(mesh, "surface_error")) out.quality.surface_error = number(mesh, "surface_error");
  if (has(mesh, "facet_size")) out.quality.facet_size = number(mesh, "facet_size");
  if (has(mesh, "facet_angle")) out.quality.facet_angle = number(mesh, "facet_angle");
  out.max_triangles = static_cast<std::size_t>(number(mesh, "max_triangles", 5e6));
  if (has(mesh, "bounds")) {
    const Value& b = member(mesh, "bounds");
    const Box box{vector3(b, "min"), vector3(b, "max")};
    if (box.lo.x >= box.hi.x || box.lo.y >= box.hi.y || box.lo.z >= box.hi.z)
      diagnostics.error(DiagnosticCode::semantic, member(b, "max").position, "/mesh/bounds/max",
                        "the bounds' max must exceed their min on every axis");
    else out.bounds = box;
  }
  const Value& output = member(spec, "output");
  out.transmission = member(output, "transmission").boolean;
  out.roughness = number(output, "roughness", 0.45);

  const std::size_t errors_before = diagnostics.list().size();
  LowerContext cx{out.tree, diagnostics, out.seed, 0, limits, false};
  const Value& scene = member(spec, "scene");
  std::set<std::string> names;
  std::vector<NodeId> roots;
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
    si.root = lower_node(cx, item, ptr);
    roots.push_back(si.root);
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
