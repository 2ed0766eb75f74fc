// The bed: one scene item per creature, placed on another item's surface by Poisson-disk
// dart throwing. Every instance draws from its species' own stream (seeded by the bed, the
// species' name and the instance's index), so one species' count moves no other's draws;
// the species are placed in the order listed, each instance clear of all placed before it.
#include "reef/compiler/lower/bed.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <type_traits>
#include <variant>

#include "reef/attr/random.hpp"
#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/lower/access.hpp"
#include "reef/compiler/lower/builder.hpp"
#include "reef/compiler/lower/creatures.hpp"
#include "reef/eval/evaluate.hpp"
#include "bed_params.hpp"
#include "surface_scatter.hpp"

namespace reef::compiler {

namespace {

constexpr double kDeg = kPi / 180.0;
constexpr int kDarts = 300;       // tries per instance before the bed is called full
constexpr int kGridCells = 48;    // along the substrate box's longest side

std::uint64_t text_salt(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

template <class S, class T>
void error_at(LowerContext& cx, const S& spec, const T& member, const std::string& message,
              DiagnosticCode code = DiagnosticCode::semantic) {
  const Origins::Written& w = bed_origin(spec, member);
  cx.diagnostics.error(code, w.value->position, w.pointer, message);
}

// A pointer's segments, unescaped (RFC 6901).
std::vector<std::string> segments(const std::string& pointer) {
  std::vector<std::string> out;
  for (std::size_t at = 1; at <= pointer.size();) {
    const std::size_t slash = std::min(pointer.find('/', at), pointer.size());
    std::string seg = pointer.substr(at, slash - at);
    for (std::size_t p = seg.find('~'); p != std::string::npos && p + 1 < seg.size(); p = seg.find('~', p + 1))
      seg.replace(p, 2, seg[p + 1] == '1' ? "/" : "~");
    out.push_back(seg);
    at = slash + 1;
  }
  return out;
}

// The value at `path`; a missing last key of a mapping is added (null) when `add`.
Value* value_at(Value& v, const std::vector<std::string>& path, bool add) {
  Value* cur = &v;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string& seg = path[i];
    Value* next = nullptr;
    if (cur->type == Value::Type::mapping) {
      next = cur->find(seg);
      if (!next && add && i + 1 == path.size()) {
        cur->members.push_back({seg, cur->position, Value{}});
        next = &cur->members.back().value;
        next->position = cur->position;
      }
    } else if (cur->type == Value::Type::sequence && !seg.empty() && seg.size() < 7 &&
               seg.find_first_not_of("0123456789") == std::string::npos) {
      const std::size_t k = std::stoul(seg);
      next = k < cur->items.size() ? &cur->items[k] : nullptr;
    }
    if (!next) return nullptr;
    cur = next;
  }
  return cur;
}

void set_number(Value& v, double x, bool integer) {
  v.type = integer ? Value::Type::integer : Value::Type::number;
  v.number = x;
  v.integer = static_cast<std::int64_t>(x);
  v.text = format_number(x);
  v.is_default = false;
}

void set_value(Value& target, const Value& chosen) {
  const Position at = target.position;
  target = chosen;
  target.position = at;
  target.is_default = false;
}

// One vary entry, checked: its target and its form.
struct Draw {
  const BedVary* entry = nullptr;
  std::vector<std::string> path;
  bool integer = false;
  double lo = 0, hi = 0;
};

// Whether the template, with `set` applied, is still a node the schema accepts.
std::string schema_error_with(const Value& templ, const std::vector<std::string>& path, const Value& value) {
  Value doc;
  doc.type = Value::Type::mapping;
  Value version;
  set_number(version, 1, true);
  Value scene;
  scene.type = Value::Type::sequence;
  scene.items.push_back(templ);
  set_value(*value_at(scene.items[0], path, true), value);
  doc.members.push_back({"version", {}, version});
  doc.members.push_back({"scene", {}, scene});
  Diagnostics local;
  if (validate_against_schema(doc, local)) return {};
  return local.list().front().message;
}

std::optional<std::vector<Draw>> read_draws(LowerContext& cx, const BedSpecies& s) {
  std::vector<Draw> out;
  bool ok = true;
  for (const BedVary& e : s.vary) {
    Draw d;
    d.entry = &e;
    d.path = segments(e.field);
    Value probe = *s.templ;
    const Value* target = value_at(probe, d.path, !e.choose.empty());
    const bool range = e.min || e.max;
    if (!target || (range && !target->is_number())) {
      error_at(cx, e, e.field,
               "'" + e.field + "' names no " + (range ? "number" : "value") +
                   " of the template: expected a pointer such as /scale, /tentacles/length or /colour");
      ok = false;
      continue;
    }
    if (range == !e.choose.empty()) {
      error_at(cx, e, e.field, "expected either {min, max} or {choose} for a varied field");
      ok = false;
      continue;
    }
    std::vector<Value> ends;
    if (range) {
      if (!(e.min && e.max)) {
        error_at(cx, e, e.field, "a range needs both min and max");
        ok = false;
        continue;
      }
      d.integer = target->type == Value::Type::integer;
      d.lo = d.integer ? std::ceil(*e.min) : *e.min;
      d.hi = d.integer ? std::floor(*e.max) : *e.max;
      if (d.lo > d.hi) {
        error_at(cx, e, e.min, "the range's min " + format_number(*e.min) + " exceeds its max " + format_number(*e.max));
        ok = false;
        continue;
      }
      for (double x : {d.lo, d.hi}) {
        Value v;
        set_number(v, x, d.integer);
        ends.push_back(v);
      }
    } else {
      for (const Value* c : e.choose) ends.push_back(*c);
    }
    // The schema's ranges are intervals: the ends decide for a range, each value for a choice.
    for (const Value& end : ends)
      if (const std::string why = schema_error_with(*s.templ, d.path, end); !why.empty()) {
        cx.diagnostics.error(DiagnosticCode::out_of_range, e.source->position, e.pointer,
                             "an instance's " + e.field + " could be " + (end.is_number() ? format_number(end.number) : end.text) +
                                 ": " + why);
        ok = false;
        break;
      }
    out.push_back(d);
  }
  if (!ok) return std::nullopt;
  return out;
}

void apply(Value& copy, const Draw& d, Pcg32& rng) {
  Value& target = *value_at(copy, d.path, true);
  if (!d.entry->choose.empty()) {
    set_value(target, *d.entry->choose[rng.below(static_cast<std::uint32_t>(d.entry->choose.size()))]);
  } else if (d.integer) {
    set_number(target, d.lo + rng.below(static_cast<std::uint32_t>(d.hi - d.lo + 1)), true);
  } else {
    set_number(target, rng.uniform(d.lo, d.hi), false);
  }
}

mat3 rotation(vec3 axis, double angle) {
  return mat3(rotate_about({1, 0, 0}, axis, angle), rotate_about({0, 1, 0}, axis, angle), rotate_about({0, 0, 1}, axis, angle));
}

// The rotation carrying +y onto the unit vector `to` by the shortest way.
mat3 y_onto(vec3 to) {
  const double c = glm::dot(vec3(0, 1, 0), to);
  if (c > 1 - 1e-12) return mat3(1.0);
  if (c < -1 + 1e-12) return rotation({1, 0, 0}, kPi);
  return rotation(glm::normalize(glm::cross(vec3(0, 1, 0), to)), std::acos(c));
}

// The lowest (or, `from_top`, the highest) point of a template's surface on the vertical
// line through its box's centre: its base (its top); the box's bottom (top) there when the
// line meets no surface.
vec3 end_of(const Tree& tree, NodeId id, bool from_top) {
  const Box b = tree.node(id).bounds;
  const vec3 c = b.centre();
  const auto inside = [&](double y) { return evaluate(tree, id, {c.x, y, c.z}).value > kIso; };
  const int steps = 256;
  const double start = from_top ? b.hi.y : b.lo.y, step = (from_top ? -1 : 1) * b.size().y / steps;
  for (int i = 0; i <= steps; ++i) {
    const double y = start + step * i;
    if (!inside(y)) continue;
    double out = i == 0 ? start : y - step, in = y;
    for (int k = 0; k < 50; ++k) {
      const double mid = 0.5 * (out + in);
      (inside(mid) ? in : out) = mid;
    }
    return {c.x, in, c.z};
  }
  return {c.x, start, c.z};
}

// Bounds how far a matrix stretches a length: the square root of Gershgorin's bound on the
// largest eigenvalue of M^T M (exact for a rotation times a uniform scale).
double stretch(const mat4& m) {
  const mat3 a = glm::transpose(mat3(m)) * mat3(m);
  double most = 0;
  for (int i = 0; i < 3; ++i) most = std::max(most, std::abs(a[0][i]) + std::abs(a[1][i]) + std::abs(a[2][i]));
  return std::sqrt(most);
}

double farthest_corner(const Box& b, vec3 c) {
  double r = 0;
  for (const vec3& p : b.corners()) r = std::max(r, glm::length(p - c));
  return r;
}

// How far from c (in the node's space) the node's surface reaches (`surface`: where F >=
// 0.5), or its support (where F > 0). A ball's, a capsule's and a round cone's follow
// from their skeletons and radii; a union's surface is its children's, an intersection's
// (a Ricci blend's with a negative exponent: a smooth one) lies within each child's, a
// difference's within its first child's; a blend's surface lies within its children's
// supports; a transform's is its child's moved. Another primitive's and another warp's lie
// within its box.
double reach(const Tree& tree, NodeId id, vec3 c, bool surface) {
  const Node& n = tree.node(id);
  const double own = farthest_corner(n.bounds, c);
  const auto over_children = [&](bool each, bool child_surface) {
    double r = each ? own : 0;
    for (NodeId k : n.children) {
      const double rk = reach(tree, k, c, child_surface);
      r = each ? std::min(r, rk) : std::max(r, rk);
    }
    return std::min(own, r);
  };
  return std::visit(
      [&](const auto& x) -> double {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Affine>) {
          const vec3 rest = vec3(x.inverse * glm::dvec4(c, 1.0));
          return std::min(own, stretch(x.forward) * reach(tree, n.children[0], rest, surface));
        } else if constexpr (std::is_same_v<T, Point>) {
          return std::min(own, glm::length(x.centre - c) + (surface ? x.shape.radius : x.shape.support()));
        } else if constexpr (std::is_same_v<T, Segment>) {
          const double r = surface ? x.shape.radius : x.shape.support();
          return std::min(own, std::max(glm::length(x.a - c), glm::length(x.b - c)) + r);
        } else if constexpr (std::is_same_v<T, Cone>) {
          // Its support is the round cone of its radii grown by the kernel's reach past the surface.
          const double grown = surface ? 0.0 : (1.0 - kernel_iso_fraction(x.kernel)) * x.effective_support();
          return std::min(own, std::max(glm::length(x.a - c) + x.radius_a, glm::length(x.b - c) + x.radius_b) + grown);
        } else if constexpr (std::is_same_v<T, Union>) {
          return over_children(false, surface);
        } else if constexpr (std::is_same_v<T, Intersection>) {
          return over_children(true, surface);
        } else if constexpr (std::is_same_v<T, RicciBlend>) {
          return ignores_zero_children(x) ? over_children(false, false) : over_children(true, surface);
        } else if constexpr (std::is_same_v<T, Difference>) {
          return std::min(own, reach(tree, n.children[0], c, surface));  // what is taken away adds nothing
        } else if constexpr (T::info.role == KindRole::combiner) {
          return over_children(false, false);
        } else {
          return own;
        }
      },
      n.data);
}

// Relabels what lowering added from `first_node` on, so every instance has its own ids.
void relabel(LowerContext& cx, std::size_t first_node, const std::string& from, const std::string& to) {
  for (std::size_t i = first_node; i < cx.tree.size(); ++i) {
    std::string& o = cx.tree.node(static_cast<NodeId>(i)).origin;
    if (o.compare(0, from.size(), from) == 0) o = to + o.substr(from.size());
  }
}

// One instance, lowered in its own frame before it is placed.
struct Instance {
  NodeId local = 0;
  std::size_t primitives = 0;
  double scale = 1, yaw = 0;
  vec3 base{0.0}, centre{0.0};  // its base and its footprint's centre, in its frame
  double height = 0;            // from its base to its top at its centre, in its frame (unscaled)
  double radius = 0;            // its footprint's radius in its frame (unscaled)
  std::string name, pointer;
};

// Where darts land: the substrate's surface triangles a species may use, by area.
class Darts {
 public:
  Darts(const std::vector<SurfaceTriangle>& all, double max_slope) {
    double total = 0;
    for (const SurfaceTriangle& t : all)
      if (t.slope <= max_slope && t.area > 0) {
        total += t.area;
        tris_.push_back(&t);
        cumulative_.push_back(total);
      }
  }
  bool empty() const { return tris_.empty(); }
  vec3 throw_one(Pcg32& rng) const {
    const double x = rng.uniform() * cumulative_.back();
    const std::size_t i = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), x) - cumulative_.begin()),
        tris_.size() - 1);
    double u = rng.uniform(), v = rng.uniform();
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const SurfaceTriangle& t = *tris_[i];
    return t.a + u * (t.b - t.a) + v * (t.c - t.a);
  }

 private:
  std::vector<const SurfaceTriangle*> tris_;
  std::vector<double> cumulative_;
};

std::string species_name(const BedSpecies& s) {
  if (!s.name.empty()) return s.name;
  if (const Value* n = s.templ->find("name"); n && n->type == Value::Type::string) return n->text;
  return text(*s.templ, "kind");
}

// Lowers instance k of species s (drawing its shape, scale and turn from the species' stream).
Instance lower_instance(LowerContext& cx, const BedSpecies& s, const std::vector<Draw>& draws, std::uint64_t stream,
                        std::size_t k, const std::string& bed_name, const std::string& species) {
  Pcg32 own(mix_seed(stream, k), 0xbed);
  const std::uint64_t shape_key = s.variants > 0 ? (1ULL << 40) + own.below(static_cast<std::uint32_t>(s.variants)) : k;
  Pcg32 shape(mix_seed(stream, shape_key), 0x5ea);
  Instance in;
  in.scale = own.uniform(s.scale[0], s.scale[1]);
  in.yaw = own.uniform(0, 2 * kPi);
  in.name = bed_name + "/" + species + "/" + std::to_string(k);
  in.pointer = pointer_append(pointer_append(s.pointer, "instances"), k);
  const std::uint64_t seed = shape.next_u32();
  Value copy = *s.templ;
  for (const Draw& d : draws) apply(copy, d, shape);
  const std::string templ_ptr = pointer_append(s.pointer, "template");
  const std::size_t nodes = cx.tree.size();
  const std::uint64_t spec_seed = cx.seed;
  cx.seed = mix_seed(spec_seed, seed);
  cx.primitives = 0;
  in.local = lower_node(cx, copy, templ_ptr);
  cx.seed = spec_seed;
  in.primitives = cx.primitives;
  relabel(cx, nodes, templ_ptr, in.pointer + "/template");
  const Box box = cx.tree.node(in.local).bounds;
  in.base = box.empty() ? vec3(0.0) : end_of(cx.tree, in.local, false);
  in.height = box.empty() ? 0.0 : end_of(cx.tree, in.local, true).y - in.base.y;
  const Footprint f = footprint(cx.tree, in.local);
  in.centre = f.centre;
  in.radius = f.radius;
  return in;
}

// The counts asked for, density turned into a count over the area each species may use.
std::optional<std::vector<std::size_t>> counts_of(LowerContext& cx, const BedSpec& bed,
                                                   const std::vector<SurfaceTriangle>& surface, std::size_t room) {
  std::vector<std::size_t> out;
  const double m2 = cx.tree.metres_per_unit * cx.tree.metres_per_unit;
  std::size_t total = 0;
  for (const BedSpecies& s : bed.species) {
    if (s.count.has_value() == s.density.has_value()) {
      cx.diagnostics.error(DiagnosticCode::semantic, s.source->position, s.pointer,
                           "a species needs how many: expected either count or density, not " +
                               std::string(s.count ? "both" : "neither"));
      return std::nullopt;
    }
    if (s.scale[0] <= 0 || s.scale[0] > s.scale[1]) {
      error_at(cx, s, s.scale, "expected a scale range [low, high] with 0 < low <= high");
      return std::nullopt;
    }
    const double area = surface_area(surface, s.max_slope);
    if (area <= 0) {
      error_at(cx, s, s.max_slope,
               "no part of the substrate's surface is within max_slope " + format_number(s.max_slope) +
                   " degrees of level: expected a larger max_slope");
      return std::nullopt;
    }
    const std::size_t n = s.count ? static_cast<std::size_t>(*s.count)
                                  : static_cast<std::size_t>(std::llround(std::min(*s.density * area * m2, 1e9)));
    total += n;
    if (total > room) {
      const std::string what = s.count ? "count" : "density";
      const std::string why = "the bed makes " + std::to_string(total) + (s.count ? "" : " (density times " +
                                                                                            format_number(area * m2) + " m2)") +
                              " or more items, past the limit of " + std::to_string(room) +
                              " more scene items: expected fewer instances";
      if (s.count) error_at(cx, s, s.count, why, DiagnosticCode::limit);
      else error_at(cx, s, s.density, why, DiagnosticCode::limit);
      return std::nullopt;
    }
    out.push_back(n);
  }
  return out;
}

}  // namespace

Footprint footprint(const Tree& tree, NodeId id) {
  const Box box = tree.node(id).bounds;
  if (box.empty()) return {};
  // Grown by 1%: a mesh's vertices lie on the surface only to within the mesher's tolerance.
  return {box.centre(), 1.01 * reach(tree, id, box.centre(), true)};
}

std::vector<SurfaceTriangle> surface_triangles(const Tree& tree, NodeId id, int cells) {
  const Box box = tree.node(id).bounds;
  std::vector<SurfaceTriangle> out;
  if (box.empty()) return out;
  const double longest = std::max({box.size().x, box.size().y, box.size().z});
  const double h = longest / cells;
  const int nx = static_cast<int>(std::ceil(box.size().x / h)) + 1, ny = static_cast<int>(std::ceil(box.size().y / h)) + 1,
            nz = static_cast<int>(std::ceil(box.size().z / h)) + 1;
  const auto at = [&](int i, int j, int k) { return box.lo + h * vec3(i, j, k); };
  std::vector<double> f(static_cast<std::size_t>(nx) * ny * nz);
  const auto index = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * ny + j) * nx + i; };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) f[index(i, j, k)] = evaluate(tree, id, at(i, j, k)).value - kIso;
  static constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
  const auto add = [&](vec3 a, vec3 b, vec3 c) {
    const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
    if (area <= 0) return;
    const FieldSample s = evaluate(tree, id, (a + b + c) / 3.0);
    const double g = glm::length(s.gradient);
    const double slope = g > 1e-12 ? std::acos(std::clamp(-s.gradient.y / g, -1.0, 1.0)) / kDeg : 90.0;
    out.push_back({a, b, c, area, slope});
  };
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        vec3 p[8];
        double v[8];
        bool any_in = false, any_out = false;
        for (int c = 0; c < 8; ++c) {
          const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
          p[c] = at(i + di, j + dj, k + dk);
          v[c] = f[index(i + di, j + dj, k + dk)];
          (v[c] > 0 ? any_in : any_out) = true;
        }
        if (!any_in || !any_out) continue;
        for (const auto& t : kTets) {
          int in[4], out_[4], ni = 0, no = 0;
          for (int c : t) (v[c] > 0 ? in[ni++] : out_[no++]) = c;
          const auto cross = [&](int a, int b) { return p[a] + (v[a] / (v[a] - v[b])) * (p[b] - p[a]); };
          if (ni == 1) add(cross(in[0], out_[0]), cross(in[0], out_[1]), cross(in[0], out_[2]));
          else if (ni == 3) add(cross(out_[0], in[0]), cross(out_[0], in[1]), cross(out_[0], in[2]));
          else if (ni == 2) {
            const vec3 ac = cross(in[0], out_[0]), ad = cross(in[0], out_[1]), bd = cross(in[1], out_[1]),
                       bc = cross(in[1], out_[0]);
            add(ac, ad, bd);
            add(ac, bd, bc);
          }
        }
      }
  return out;
}

double surface_area(const std::vector<SurfaceTriangle>& triangles, double max_slope) {
  double a = 0;
  for (const SurfaceTriangle& t : triangles)
    if (t.slope <= max_slope) a += t.area;
  return a;
}

std::vector<SceneItem> expand_bed(LowerContext& cx, const Value& v, const std::string& ptr, const std::string& name,
                                  const std::vector<SceneItem>& written, std::size_t room) {
  const BedSpec bed = read_bed(v, ptr);
  const auto substrate = std::find_if(written.begin(), written.end(), [&](const SceneItem& i) { return i.name == bed.onto; });
  if (substrate == written.end()) {
    std::vector<std::string> names;
    std::string listed;
    for (const SceneItem& i : written) {
      names.push_back(i.name);
      listed += (listed.empty() ? "'" : ", '") + i.name + "'";
    }
    const std::string near = closest_match(bed.onto, names);
    const Origins::Written& w = bed_origin(bed, bed.onto);
    cx.diagnostics.error(DiagnosticCode::unknown_name, w.value->position, w.pointer,
                         "no scene item is named '" + bed.onto + "': expected one of the items the scene writes (" +
                             (listed.empty() ? std::string("none") : listed) + "), not a bed",
                         near.empty() ? std::string() : "did you mean '" + near + "'?");
    return {};
  }
  const NodeId rock = substrate->root;
  const std::vector<SurfaceTriangle> surface = surface_triangles(cx.tree, rock, kGridCells);
  if (surface.empty()) {
    error_at(cx, bed, bed.onto,
             "the item '" + bed.onto + "' has no surface to place creatures on: its field never reaches the surface "
             "value (0.5) inside its box: expected an item with a surface");
    return {};
  }
  Box extent;
  for (const SurfaceTriangle& t : surface) {
    extent.expand(t.a);
    extent.expand(t.b);
    extent.expand(t.c);
  }
  const auto counts = counts_of(cx, bed, surface, room);
  if (!counts) return {};

  // Every instance first: the footprints set the hash grid's cell.
  const std::uint64_t bed_stream = mix_seed(cx.seed, text_salt("bed/" + name) ^ static_cast<std::uint64_t>(bed.seed));
  std::vector<std::vector<Instance>> instances(bed.species.size());
  std::set<std::string> species_names;
  double largest = 0;
  std::size_t primitives = 0;
  for (std::size_t si = 0; si < bed.species.size(); ++si) {
    const BedSpecies& s = bed.species[si];
    const std::string species = species_name(s);
    if (!species_names.insert(species).second) {
      cx.diagnostics.error(DiagnosticCode::duplicate_name, s.source->position, s.pointer,
                           "two species of the bed are named '" + species + "': expected a name of its own for each");
      return {};
    }
    const auto draws = read_draws(cx, s);
    if (!draws) return {};
    const std::uint64_t stream = mix_seed(bed_stream, text_salt(species) + static_cast<std::uint64_t>(s.seed));
    const std::size_t errors = cx.diagnostics.list().size();
    for (std::size_t k = 0; k < (*counts)[si]; ++k) {
      Instance in = lower_instance(cx, s, *draws, stream, k, name, species);
      if (cx.diagnostics.list().size() > errors) return {};  // one instance's error is every instance's
      primitives += in.primitives;
      const double across = 2 * in.scale * in.radius;
      if (in.radius <= 0 || across > extent.diagonal()) {
        error_at(cx, s, s.templ,
                 "an instance of '" + species + "' has a footprint " + format_number(across) +
                     " across (the sphere about its box's centre holding its surface, at scale " + format_number(in.scale) +
                     "), larger than the substrate '" + bed.onto + "', whose surface is " +
                     format_number(extent.diagonal()) + " across: expected smaller instances or a larger substrate");
        return {};
      }
      if (s.press > 0.5 * in.scale * in.height) {
        error_at(cx, s, s.press,
                 "press " + format_number(s.press) + " sinks an instance of '" + species + "' (" +
                     format_number(in.scale * in.height) + " high at its centre, at scale " + format_number(in.scale) +
                     ") more than half its height into the substrate: expected a press of at most " +
                     format_number(0.5 * in.scale * in.height));
        return {};
      }
      largest = std::max(largest, in.scale * in.radius + 0.5 * s.clearance);
      instances[si].push_back(std::move(in));
    }
  }

  SurfaceSearchSettings ss;
  ss.step = extent.diagonal() / (8.0 * kGridCells);
  ss.max_steps = 64;
  SurfaceScatter kept([&cx, rock](vec3 p) { return evaluate(cx.tree, rock, p); }, ss, std::max(2 * largest, 1e-9));
  std::vector<SceneItem> out;
  for (std::size_t si = 0; si < bed.species.size(); ++si) {
    const BedSpecies& s = bed.species[si];
    const Darts darts(surface, s.max_slope);
    const bool creature = find_creature(text(*s.templ, "kind")) != nullptr;
    const std::uint64_t stream = mix_seed(bed_stream, text_salt(species_name(s)) + static_cast<std::uint64_t>(s.seed));
    for (std::size_t k = 0; k < instances[si].size(); ++k) {
      const Instance& in = instances[si][k];
      Pcg32 rng(mix_seed(stream, k), 0xda7);
      const double radius = in.scale * in.radius + 0.5 * s.clearance;
      std::optional<mat4> placed;
      for (int tries = 0; tries < kDarts && !placed; ++tries) {
        const auto hit = kept.land(darts.throw_one(rng));
        if (!hit || std::acos(std::clamp(hit->normal.y, -1.0, 1.0)) / kDeg > s.max_slope) continue;
        const vec3 up = s.orient == BedOrient::normal ? hit->normal : vec3(0, 1, 0);
        const mat3 turn = y_onto(up) * rotation({0, 1, 0}, in.yaw) * in.scale;
        const vec3 seat = hit->point - s.press * up;
        const vec3 centre = seat + turn * (in.centre - in.base);
        if (kept.room(centre, radius, 1.0) < radius) continue;
        kept.keep(centre, radius);
        mat4 m(turn);
        m[3] = glm::dvec4(seat - turn * in.base, 1.0);
        placed = m;
      }
      if (!placed) {
        const std::string why = "only " + std::to_string(k) + " of the " + std::to_string(instances[si].size()) + " '" +
                                species_name(s) + "' asked for fit on '" + bed.onto + "' (each a footprint about " +
                                format_number(2 * radius) + " across, clear of all placed before it; " +
                                std::to_string(kDarts) + " darts found no room for the next): expected fewer or smaller instances";
        if (s.count) error_at(cx, s, s.count, why);
        else error_at(cx, s, s.density, why);
        return {};
      }
      SceneItem item;
      item.name = in.name;
      item.kind = text(*s.templ, "kind");
      item.pointer = in.pointer;
      item.position = s.templ->position;
      item.creature = creature;
      item.pieces = creature ? 1 : 0;
      item.bed = name;
      item.substrate = bed.onto;
      item.root = add_node(cx.tree, Affine::from_matrix(*placed), {in.local}, in.pointer);
      // Pressed, it yields to the substrate as a soft item to a firm one (lower.cpp's contact).
      item.pressed = s.press > 0;
      if (item.pressed) item.root = add_node(cx.tree, Difference{}, {item.root, rock}, pointer_append(in.pointer, "press"));
      out.push_back(std::move(item));
    }
  }
  cx.primitives = primitives;
  return out;
}

}  // namespace reef::compiler
