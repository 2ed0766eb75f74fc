#include "reef/compiler/lower/pattern.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "reef/attr/noise.hpp"
#include "reef/attr/random.hpp"
#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/lower/access.hpp"
#include "reef/compiler/lower/builder.hpp"
#include "reef/compiler/lower/phyllotaxis.hpp"
#include "reef/eval/evaluate.hpp"
#include "reef/search/surface_search.hpp"
#include "surface_scatter.hpp"

namespace reef::compiler {

namespace {

constexpr double kDeg = kPi / 180.0;

// Where one copy goes: the map from the template's space into the pattern's.
struct CopyPlacement {
  mat4 frame{1.0};
  vec3 position{0.0};   // where coherent noise is sampled for this copy
  vec3 direction{0.0};  // outward: the ring's radius, the surface normal
  double depth = 0.0;   // how far below the surface a scattered copy was pushed
  int cycle = 0;        // a phyllotaxis copy's cycle, in the order placed
};

// One `vary` entry: the template field it sets and how.
struct Variation {
  std::vector<std::string> path;  // the pointer's segments
  const Value* entry = nullptr;
  double base = 0.0;
  bool noise = false;
  double lo = 0.0, hi = 0.0;  // the draw's range, or the noise amplitude in lo
  double frequency = 1.0;
};

std::vector<std::string> split_pointer(const std::string& pointer) {
  std::vector<std::string> out;
  std::size_t at = 1;
  while (at <= pointer.size()) {
    const std::size_t slash = pointer.find('/', at);
    std::string seg = pointer.substr(at, slash == std::string::npos ? std::string::npos : slash - at);
    for (std::size_t p = seg.find('~'); p != std::string::npos && p + 1 < seg.size(); p = seg.find('~', p + 1))
      seg.replace(p, 2, seg[p + 1] == '1' ? "/" : "~");
    out.push_back(seg);
    if (slash == std::string::npos) break;
    at = slash + 1;
  }
  return out;
}

Value* at_path(Value& v, const std::vector<std::string>& path) {
  Value* cur = &v;
  for (const std::string& seg : path) {
    if (cur->type == Value::Type::mapping) {
      cur = cur->find(seg);
    } else if (cur->type == Value::Type::sequence) {
      if (seg.empty() || seg.find_first_not_of("0123456789") != std::string::npos) return nullptr;
      const std::size_t i = std::stoul(seg.size() > 6 ? "999999" : seg);
      cur = i < cur->items.size() ? &cur->items[i] : nullptr;
    } else {
      return nullptr;
    }
    if (!cur) return nullptr;
  }
  return cur;
}

void set_number(Value& v, double x) {
  v.type = Value::Type::number;
  v.number = x;
  v.text = format_number(x);
  v.is_default = false;
}

// Copies the template's numeric fields may take, checked against the schema at both ends
// of each variation (the schema's ranges are intervals, so the ends decide).
bool check_variation_ends(LowerContext& cx, const Value& child, const Variation& var, const std::string& vary_ptr) {
  for (double end : {var.noise ? var.base - var.lo : var.lo, var.noise ? var.base + var.lo : var.hi}) {
    Value doc;
    doc.type = Value::Type::mapping;
    Value version;
    set_number(version, 1);
    version.type = Value::Type::integer;
    version.integer = 1;
    Value scene;
    scene.type = Value::Type::sequence;
    scene.items.push_back(child);
    set_number(*at_path(scene.items[0], var.path), end);
    doc.members.push_back({"version", {}, version});
    doc.members.push_back({"scene", {}, scene});
    Diagnostics local;
    if (validate_against_schema(doc, local)) continue;
    const Diagnostic& d = local.list().front();
    cx.diagnostics.error(DiagnosticCode::out_of_range, var.entry->position, vary_ptr,
                         "a copy's " + text(*var.entry, "field") + " would be " + format_number(end) + ": " + d.message);
    return false;
  }
  return true;
}

std::vector<Variation> read_variations(LowerContext& cx, const Value& v, const std::string& ptr) {
  std::vector<Variation> out;
  const Value& child = member(v, "child");
  const Value& list = member(v, "vary");
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const Value& e = list.items[i];
    const std::string ep = pointer_append(pointer_append(ptr, "vary"), i);
    Variation var;
    var.entry = &e;
    var.path = split_pointer(text(e, "field"));
    Value probe = child;
    const Value* target = at_path(probe, var.path);
    auto error = [&](const std::string& key, const std::string& message) {
      cx.diagnostics.error(DiagnosticCode::semantic, member(e, key).position, pointer_append(ep, key), message);
    };
    if (!target || !target->is_number()) {
      error("field", "'" + text(e, "field") + "' names no number of the template: expected a pointer such as /radius or /b/1");
      continue;
    }
    var.base = target->number;
    const bool range = has(e, "min") || has(e, "max");
    var.noise = has(e, "noise");
    if (range == var.noise) {
      error("field", "expected either {min, max} or {noise, frequency} for a varied field");
      continue;
    }
    if (range && !(has(e, "min") && has(e, "max"))) {
      error(has(e, "min") ? "min" : "max", "a range needs both min and max");
      continue;
    }
    var.lo = var.noise ? number(e, "noise") : number(e, "min");
    var.hi = var.noise ? 0.0 : number(e, "max");
    var.frequency = number(e, "frequency", 1.0);
    if (range && var.lo > var.hi) {
      error("min", "the range's min " + format_number(var.lo) + " exceeds its max " + format_number(var.hi));
      continue;
    }
    if (check_variation_ends(cx, child, var, ep)) out.push_back(var);
  }
  return out;
}

mat3 rotation(vec3 axis, double angle) {
  return mat3(rotate_about({1, 0, 0}, axis, angle), rotate_about({0, 1, 0}, axis, angle), rotate_about({0, 0, 1}, axis, angle));
}

// The rotation that carries +y onto the unit vector `to` by the shortest way.
mat3 y_onto(vec3 to) {
  const vec3 y{0, 1, 0};
  const double c = glm::dot(y, to);
  if (c > 1 - 1e-12) return mat3(1.0);
  if (c < -1 + 1e-12) return rotation({1, 0, 0}, kPi);
  return rotation(glm::normalize(glm::cross(y, to)), std::acos(c));
}

mat4 place(vec3 origin, const mat3& turn) {
  mat4 m(turn);
  m[3] = glm::dvec4(origin, 1.0);
  return m;
}

std::vector<CopyPlacement> ring_placements(const Value& v) {
  const int count = static_cast<int>(number(v, "count"));
  const vec3 axis_in = vector3(v, "axis", {0, 1, 0});
  const vec3 axis = glm::length(axis_in) > 0 ? glm::normalize(axis_in) : vec3(0, 1, 0);
  const mat3 base = y_onto(axis);
  const vec3 centre = vector3(v, "centre");
  const double radius = number(v, "radius"), start = number(v, "start_angle") * kDeg;
  const bool orient = member(v, "orient").boolean;
  std::vector<CopyPlacement> out;
  for (int k = 0; k < count; ++k) {
    const double a = start + 2 * kPi * k / count;
    const mat3 turn = rotation(axis, a) * base;
    const vec3 at = centre + radius * (turn * vec3(1, 0, 0));
    out.push_back({place(at, orient ? turn : mat3(1.0)), at, turn * vec3(1, 0, 0)});
  }
  return out;
}

std::vector<CopyPlacement> grid_placements(const Value& v, std::size_t limit) {
  const std::vector<double> n = numbers(v, "counts");
  if (n[0] * n[1] * n[2] > double(limit)) return std::vector<CopyPlacement>(limit + 1);  // refused by the caller, unbuilt
  const vec3 spacing = vector3(v, "spacing", {1, 1, 1}), centre = vector3(v, "centre");
  std::vector<CopyPlacement> out;
  for (int i = 0; i < static_cast<int>(n[0]); ++i)
    for (int j = 0; j < static_cast<int>(n[1]); ++j)
      for (int k = 0; k < static_cast<int>(n[2]); ++k) {
        const vec3 at = centre + spacing * (vec3(i, j, k) - 0.5 * (vec3(n[0], n[1], n[2]) - 1.0));
        out.push_back({place(at, mat3(1.0)), at});
      }
  return out;
}

// The most starts a grid scatter may have: beyond, the spacing is too fine for the target.
constexpr std::size_t kMostGridStarts = 2'000'000;

double grid_starts(const Box& box, double h) {
  const vec3 n = glm::floor(box.size() / h) + 1.0;
  return n.x * n.y * n.z;
}

// The box's grid at pitch h, each row and layer shifted by half a pitch from the one before.
std::vector<vec3> staggered_grid(const Box& box, double h) {
  const vec3 n = glm::floor(box.size() / h) + 1.0;
  std::vector<vec3> out;
  for (int j = 0; j < static_cast<int>(n.y); ++j)
    for (int k = 0; k < static_cast<int>(n.z); ++k)
      for (int i = 0; i < static_cast<int>(n.x); ++i)
        out.push_back(box.lo + h * vec3(i + 0.5 * ((j + k) % 2), j, k + 0.5 * (j % 2)));
  return out;
}

// Copies over the target's surface with a minimum spacing, by the bump method the star
// shares (surface_scatter.hpp): each start is moved onto the surface by the search, kept
// where no copy lies nearer than the spacing (a disc of half the spacing each), and
// pushed in by a seeded inset. poisson: the starts are darts, uniform in the target's
// box; grid: the points of a staggered grid over the box at the spacing, in order (the
// paper's grid of points, section 5.2), from the box's bottom up.
std::vector<CopyPlacement> scatter_placements(const Value& v, const Tree& tree, NodeId target, Pcg32& rng) {
  const double spacing = number(v, "spacing");
  const std::size_t wanted = static_cast<std::size_t>(number(v, "count"));
  const std::vector<double> inset = numbers(v, "inset");
  const bool orient = member(v, "orient").boolean;
  const Box box = tree.node(target).bounds;
  // Steps a 200th of the target's size: below any part a mesh would show, and two sizes
  // reached within the steps allowed, whatever the spacing.
  SurfaceSearchSettings ss;
  ss.step = glm::length(box.size()) / 200;
  ss.max_steps = 400;
  SurfaceScatter surface([&tree, target](vec3 p) { return evaluate(tree, target, p); }, ss, spacing);
  std::vector<CopyPlacement> out;
  const std::size_t limit = wanted ? wanted : 10000;
  // One start: false when it found the surface but had no room there.
  auto try_start = [&](vec3 start, double depth) {
    if (surface.field()(start).value <= 0.0) return true;  // outside the support the search has no normal to follow
    const auto hit = surface.land(start);
    if (!hit) return true;
    if (surface.room(hit->point, 0.5 * spacing, 1.0) < 0.5 * spacing) return false;
    surface.keep(hit->point, 0.5 * spacing);
    const mat3 turn(hit->tangent, hit->normal, glm::cross(hit->tangent, hit->normal));
    out.push_back({place(pushed_in(*hit, depth), orient ? turn : mat3(1.0)), hit->point, hit->normal, depth});
    return true;
  };
  if (text(v, "method") == "grid") {
    for (const vec3& start : staggered_grid(box, spacing)) {
      if (out.size() >= limit) break;
      try_start(start, rng.uniform(inset[0], inset[1]));
    }
    return out;
  }
  int misses = 0;
  for (int attempt = 0; attempt < 50000 && misses < 400 && out.size() < limit; ++attempt) {
    const vec3 start{rng.uniform(box.lo.x, box.hi.x), rng.uniform(box.lo.y, box.hi.y), rng.uniform(box.lo.z, box.hi.z)};
    const std::size_t before = out.size();
    const bool room = try_start(start, rng.uniform(inset[0], inset[1]));
    if (!room) ++misses;
    else if (out.size() > before) misses = 0;
  }
  return out;
}

// The scatter's copies on its target, or an error naming why there are none or too few.
// Errors before `errors_before` (the pattern's own, from its vary list) skip the placement.
std::vector<CopyPlacement> scatter_on_target(LowerContext& cx, const Value& v, const std::string& ptr, std::optional<NodeId>& base,
                                    Pcg32& rng, std::size_t errors_before) {
  auto error = [&](const std::string& key, const std::string& message) {
    cx.diagnostics.error(DiagnosticCode::semantic, member(v, key).position, pointer_append(ptr, key), message);
  };
  base = lower_node(cx, member(v, "onto"), pointer_append(ptr, "onto"));
  const Box box = cx.tree.node(*base).bounds;
  const double spacing = number(v, "spacing");
  if (box.empty() || cx.diagnostics.list().size() > errors_before) {
    if (cx.diagnostics.list().size() == errors_before) error("onto", "the scatter's target has no surface to place copies on");
    return {};
  }
  if (spacing > glm::length(box.size())) {
    error("spacing", "found spacing " + format_number(spacing) + ", larger than the whole target (" +
                         format_number(glm::length(box.size())) + " across its box): expected a spacing that leaves room for copies");
    return {};
  }
  if (text(v, "method") == "grid" && grid_starts(box, spacing) > double(kMostGridStarts)) {
    error("spacing", "found spacing " + format_number(spacing) + ", which lays a grid of " + format_number(grid_starts(box, spacing)) +
                         " starts over the target's box: expected a spacing that needs at most " +
                         std::to_string(kMostGridStarts) + " starts");
    return {};
  }
  std::vector<CopyPlacement> placements = scatter_placements(v, cx.tree, *base, rng);
  const std::size_t wanted = static_cast<std::size_t>(number(v, "count"));
  if (placements.empty())
    error("onto", "no copy could be placed on the target's surface: expected a target with a surface and a "
                "spacing below its size (found spacing " + format_number(spacing) + ")");
  else if (wanted && placements.size() < wanted)
    error("count", "only " + std::to_string(placements.size()) + " copies fit on the target at spacing " + format_number(spacing) +
                       ", expected " + std::to_string(wanted) + ": lower the count or the spacing");
  return placements;
}

// The meridian of a node's surface about the vertical line through its box's centre, from
// the bottom up: the outermost crossing along rays fanned from that centre.
std::optional<RevolutionCurve> meridian_of(const Tree& tree, NodeId id, vec3& centre) {
  const Box box = tree.node(id).bounds;
  centre = 0.5 * (box.lo + box.hi);
  const double reach = glm::length(box.size());
  auto f = [&](vec3 p) { return evaluate(tree, id, p).value - kIso; };
  if (f(centre) <= 0) return std::nullopt;
  std::vector<glm::dvec2> points;
  const int rays = 96, steps = 512;
  for (int k = 0; k <= rays; ++k) {
    const double phi = kPi * (1.0 - double(k) / rays);  // from straight down to straight up
    const vec3 d{std::sin(phi), std::cos(phi), 0};
    double inside = 0, outside = -1;
    for (int i = 1; i <= steps; ++i) {
      const double t = reach * i / steps;
      if (f(centre + t * d) > 0) inside = t, outside = -1;
      else if (outside < 0) outside = t;
    }
    if (outside < 0) return std::nullopt;
    for (int b = 0; b < 60; ++b) {
      const double mid = 0.5 * (inside + outside);
      (f(centre + mid * d) > 0 ? inside : outside) = mid;
    }
    const vec3 q = centre + inside * d;
    points.push_back({q.x - centre.x, q.y - centre.y});
  }
  return RevolutionCurve::polyline(points);
}

std::uint64_t pointer_salt(const std::string& ptr) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : ptr) h = (h ^ c) * 1099511628211ULL;
  return h;
}

// Names what a copy's lowering added after the copy, so every copy has its own ids.
void relabel(LowerContext& cx, std::size_t first_node, const std::string& from, const std::string& to) {
  for (std::size_t i = first_node; i < cx.tree.size(); ++i) {
    std::string& o = cx.tree.node(static_cast<NodeId>(i)).origin;
    if (o.compare(0, from.size(), from) == 0) o = to + o.substr(from.size());
  }
}

// The cycles' sizes and the settings of the one phyllotaxis (the anemone's crown's), read
// from the pattern node; cycles go in the order listed, from the curve's first point on.
PhyllotaxisSettings phyllotaxis_settings(const LowerContext& cx, const Value& v, Pcg32& rng) {
  PhyllotaxisSettings ps;
  ps.last_listed_first = false;
  for (const Value& c : member(v, "cycles").items) ps.cycles.push_back(static_cast<int>(c.number));
  ps.emergent = ps.cycles.empty();  // cycles: fill
  const double size = number(v, "size");
  for (double x : numbers(v, "cycle_scale")) ps.radii.push_back(size * x);
  if (ps.radii.empty()) ps.radii.push_back(size);
  const Value& divergence = member(v, "divergence_angle");
  ps.divergence_degrees = divergence.is_number() ? divergence.number : kGoldenAngleDegrees;
  ps.epsilon = number(v, "epsilon") * size;
  ps.irregularity = number(v, "irregularity");
  ps.noise_scale = 6 * size;  // neighbours a few copies apart move together
  ps.seed = rng.next_u32();
  ps.limit = cx.limits.max_primitives;
  return ps;
}

// The generating curve: the profile given, or the meridian of the `on` node's surface.
std::optional<RevolutionCurve> phyllotaxis_curve(LowerContext& cx, const Value& v, const std::string& ptr,
                                                 std::optional<NodeId>& base, vec3& centre) {
  auto error = [&](const std::string& key, const std::string& message) {
    cx.diagnostics.error(DiagnosticCode::semantic, member(v, key).position, pointer_append(ptr, key), message);
  };
  if (has(v, "profile")) {
    std::vector<glm::dvec2> points;
    for (const Value& q : member(v, "profile").items) points.push_back({q.items[0].number, q.items[1].number});
    for (const glm::dvec2& q : points)
      if (q.x < 0) {
        error("profile", "a generating curve's radius must not be negative, found " + format_number(q.x));
        return std::nullopt;
      }
    return RevolutionCurve::polyline(points);
  }
  base = lower_node(cx, member(v, "onto"), pointer_append(ptr, "onto"));
  auto meridian = meridian_of(cx.tree, *base, centre);
  if (!meridian)
    error("onto", "the node has no surface around the vertical line through its centre: expected a closed shape "
                "that holds its box's centre");
  return meridian;
}

std::vector<CopyPlacement> phyllotaxis_placements(LowerContext& cx, const Value& v, const std::string& ptr,
                                         std::optional<NodeId>& base, Pcg32& rng) {
  PhyllotaxisSettings ps = phyllotaxis_settings(cx, v, rng);
  const double size = number(v, "size");
  const std::vector<double> scale = numbers(v, "cycle_scale");
  auto error = [&](const std::string& key, const std::string& message) {
    cx.diagnostics.error(DiagnosticCode::semantic, member(v, key).position, pointer_append(ptr, key), message);
  };
  const std::vector<double> span = numbers(v, "span");
  if (!(span[0] < span[1]) || span[0] < 0 || span[1] > 1) {
    error("span", "expected 0 <= start < end <= 1");
    return {};
  }
  vec3 centre(0.0);
  const auto curve = phyllotaxis_curve(cx, v, ptr, base, centre);
  if (!curve) return {};
  if (curve->length() <= 0) {
    error(has(v, "profile") ? "profile" : "onto", "the generating curve has no length");
    return {};
  }
  ps.curve = *curve;
  ps.start = span[0] * curve->length();
  ps.end = span[1] * curve->length();
  const PhyllotaxisResult placed = place_phyllotaxis(ps);
  using Failure = PhyllotaxisResult::Failure;
  if (placed.failure != Failure::none) {
    const std::string found = " (found size " + format_number(size) + " on a curve " + format_number(curve->length()) + " long)";
    if (placed.failure == Failure::limit)
      error("cycles", "the pattern places " + placed.error + ", past the primitive limit: expected fewer copies");
    else if (placed.failure == Failure::cycle_short)
      error("cycles", placed.error + " copies, and the curve has no more room" + found + ": expected fewer or smaller copies");
    else
      error("cycles", "the copies do not fit on the curve: " + placed.error + found + ": expected smaller copies or a longer span");
    return {};
  }
  const FieldFunction field = [&cx, &base](vec3 p) { return evaluate(cx.tree, *base, p); };
  SurfaceSearchSettings ss;
  ss.step = 0.25 * size;
  const bool orient = member(v, "orient").boolean;
  std::vector<CopyPlacement> out;
  for (const Placement& c : placed.placements) {
    vec3 at = centre + vec3(c.x, c.y, c.z), normal = glm::normalize(c.normal);
    if (base)
      if (const auto hit = find_surface(field, at, ss)) at = hit->point, normal = hit->normal;
    const vec3 back = -glm::normalize(c.tangent);
    const vec3 x = glm::normalize(back - glm::dot(back, normal) * normal);
    const mat3 turn(x, normal, glm::cross(x, normal));
    const double k = scale.empty() ? 1.0 : scale[std::min<std::size_t>(c.cycle, scale.size() - 1)];
    out.push_back({place(at, (orient ? turn : mat3(1.0)) * k), at, normal, 0.0, c.cycle});
  }
  return out;
}

}  // namespace

bool is_pattern(std::string_view kind) {
  return kind == "ring" || kind == "grid" || kind == "scatter" || kind == "phyllotaxis";
}

NodeId lower_pattern(LowerContext& cx, const Value& v, const std::string& ptr, const std::string& kind) {
  const std::size_t errors_before = cx.diagnostics.list().size();
  Pcg32 rng(mix_seed(cx.seed, static_cast<std::uint64_t>(number(v, "seed", 0)) ^ pointer_salt(ptr)), 41);
  const std::vector<Variation> vary = read_variations(cx, v, ptr);
  std::optional<NodeId> base;
  std::vector<CopyPlacement> placements;
  if (kind == "ring") placements = ring_placements(v);
  else if (kind == "grid") placements = grid_placements(v, cx.limits.max_primitives);
  else if (kind == "phyllotaxis") {
    if (has(v, "profile") == has(v, "onto"))
      cx.diagnostics.error(DiagnosticCode::semantic, v.position, ptr,
                           "a phyllotaxis needs its surface: expected either a profile or an onto node, not both");
    else placements = phyllotaxis_placements(cx, v, ptr, base, rng);
  } else {
    placements = scatter_on_target(cx, v, ptr, base, rng, errors_before);
  }
  if (placements.size() > cx.limits.max_primitives) {
    cx.diagnostics.error(DiagnosticCode::limit, v.position, ptr,
                         "the pattern makes more than " + std::to_string(cx.limits.max_primitives) +
                             " copies, each at least one primitive, past the limit of " +
                             std::to_string(cx.limits.max_primitives) + " primitives: expected fewer copies");
    cx.limit_reported = true;
    return add_node(cx.tree, Union{}, {}, ptr);
  }
  if (text(v, "join") == "controlled" && !base && cx.diagnostics.list().size() == errors_before)
    cx.diagnostics.error(DiagnosticCode::semantic, member(v, "join").position, pointer_append(ptr, "join"),
                         "join: controlled blends each copy with the node it sits on, and this pattern has none: "
                         "expected an onto node, or join sum or union");
  if (cx.diagnostics.list().size() > errors_before) return add_node(cx.tree, Union{}, {}, ptr);

  const Value& child = member(v, "child");
  const std::string child_ptr = pointer_append(ptr, "child");
  GradientNoise noise(mix_seed(cx.seed, pointer_salt(ptr) + 7));
  std::vector<NodeId> copies;
  for (std::size_t k = 0; k < placements.size(); ++k) {
    Value copy = child;
    for (const Variation& var : vary) {
      const double x = var.noise ? var.base + var.lo * std::clamp(noise.at(var.frequency * placements[k].position), -1.0, 1.0)
                                 : rng.uniform(var.lo, var.hi);
      set_number(*at_path(copy, var.path), x);
    }
    const std::size_t nodes = cx.tree.size(), primitives = cx.primitives;
    NodeId id = lower_node(cx, copy, child_ptr);
    const std::string copy_ptr = pointer_append(pointer_append(ptr, "copies"), k);
    relabel(cx, nodes, child_ptr, pointer_append(copy_ptr, "child"));
    copies.push_back(add_node(cx.tree, Affine::from_matrix(placements[k].frame), {id}, copy_ptr));
    // On the copy's node, in the pattern's space; the copy's own features are moved by it.
    NodeFeature placed{"pattern_copy", placements[k].cycle, vec3(placements[k].frame[3]), placements[k].direction};
    placed.depth = placements[k].depth;
    cx.tree.node(copies.back()).features.push_back(placed);
    // One copy's errors are every copy's: say them once. Past the limit, stop at once.
    if (cx.diagnostics.list().size() > errors_before) break;
    if (k == 0 && (cx.primitives - primitives) * placements.size() > cx.limits.max_primitives) {
      cx.diagnostics.error(DiagnosticCode::limit, v.position, ptr,
                           "the pattern makes " + std::to_string(placements.size()) + " copies of " +
                               std::to_string(cx.primitives - primitives) + " primitives, more than the limit of " +
                               std::to_string(cx.limits.max_primitives) + " primitives: expected fewer copies");
      cx.limit_reported = true;
      break;
    }
  }
  const std::string join = text(v, "join", "union");
  if (join == "controlled") return add_node(cx.tree, Sum{}, {*base, add_node(cx.tree, Union{}, copies, ptr + "/copies")}, ptr);
  if (base) copies.insert(copies.begin(), *base);
  if (join == "sum") return add_node(cx.tree, Sum{}, copies, ptr);
  return add_node(cx.tree, Union{}, copies, ptr);
}

}  // namespace reef::compiler
