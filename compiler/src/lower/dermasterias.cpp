#include "reef/compiler/lower/dermasterias.hpp"

#include <cmath>

#include "reef/attr/random.hpp"
#include "reef/compiler/lower/access.hpp"
#include "reef/compiler/lower/builder.hpp"
#include "reef/eval/evaluate.hpp"
#include "reef/search/surface_search.hpp"

namespace reef::compiler {

namespace {

constexpr double kDeg = kPi / 180.0;

// One arm's chain of warps, kept so bump positions can be carried through it.
struct ArmFrame {
  Affine flatten, side_in, side_out, place;
  Bend tip, side;
  double length = 0, start = 0, base_radius = 0, tip_radius = 0;
  vec3 to_world(vec3 p) const {
    p = deform(flatten, p);
    p = deform(tip, p);
    p = deform(side_out, deform(side, deform(side_in, p)));
    return deform(place, p);
  }
};

}  // namespace

NodeId lower_dermasterias(LowerContext& cx, const Value& spec, const std::string& ptr) {
  Tree& tree = cx.tree;
  const std::uint64_t seed = mix_seed(cx.seed, static_cast<std::uint64_t>(number(spec, "seed", 0)) + 0xde57);
  Pcg32 shape_rng(seed, 21);  // draws the varying shape parameters, in a fixed order
  const Value& arms = member(spec, "arms");
  const Value& disk = member(spec, "disk");
  const Value& bumps = member(spec, "bumps");
  const Value& colours = member(spec, "colours");
  const std::string ap = pointer_append(ptr, "arms"), bp = pointer_append(ptr, "bumps");
  auto semantic = [&](const Value& where, const std::string& pointer, const std::string& message) {
    cx.diagnostics.error(DiagnosticCode::semantic, where.position, pointer, message).token = where.is_written_scalar();
  };

  const int count = static_cast<int>(number(arms, "count", 5));
  const double length = varying(arms, "length", shape_rng, 10);
  const double base_r = varying(arms, "base_radius", shape_rng, 2.3);
  const double tip_r = varying(arms, "tip_radius", shape_rng, 0.7);
  const double flatten = varying(arms, "flatten", shape_rng, 0.6);
  const double tip_lift = varying(arms, "tip_lift", shape_rng, 25);
  const double leg_bend = varying(arms, "bend", shape_rng, 0);
  const double webbing = varying(arms, "webbing", shape_rng, 0.35);
  const double disk_r = varying(disk, "radius", shape_rng, 4.0);
  const double disk_h = varying(disk, "height", shape_rng, 2.6);
  const double bump_r = varying(bumps, "radius", shape_rng, 0.3);
  const double density = varying(bumps, "density", shape_rng, 2.5);
  const double inset_max = varying(bumps, "inset", shape_rng, 1.3);
  for (const char* key : {"length", "base_radius", "tip_radius", "flatten", "tip_lift", "bend", "webbing"}) {
    const Value& m = member(arms, key);
    if (m.type == Value::Type::mapping && number(m, "min") > number(m, "max"))
      semantic(m, pointer_append(ap, key), "the range's min must not exceed its max");
  }
  const std::vector<double> angles = numbers(arms, "angles"), lengths = numbers(arms, "lengths");
  if (!angles.empty() && static_cast<int>(angles.size()) != count)
    semantic(member(arms, "angles"), pointer_append(ap, "angles"),
             "found " + std::to_string(angles.size()) + " angles for " + std::to_string(count) + " arms, expected one per arm");
  if (!lengths.empty() && static_cast<int>(lengths.size()) != count)
    semantic(member(arms, "lengths"), pointer_append(ap, "lengths"),
             "found " + std::to_string(lengths.size()) + " lengths for " + std::to_string(count) + " arms, expected one per arm");
  if (tip_r >= base_r)
    semantic(member(arms, "tip_radius"), pointer_append(ap, "tip_radius"), "an arm's tip must be narrower than its base");
  const double min_length = lengths.empty() ? length : *std::min_element(lengths.begin(), lengths.end());
  if (min_length <= disk_r + tip_r)
    semantic(member(arms, "length"), pointer_append(ap, "length"),
             "the arms must reach past the disk: length " + format_number(min_length) + " is not beyond the disk radius " +
                 format_number(disk_r));
  if (cx.diagnostics.has_errors()) return add_node(tree, Sum{}, {}, ptr);

  const Colour skin = colour_from_hex(text(colours, "skin")).value_or(Colour{0.79, 0.42, 0.2});
  const Colour blotch = colour_from_hex(text(colours, "blotch")).value_or(Colour{0.54, 0.23, 0.13});
  const Colour outline = colour_from_hex(text(colours, "outline")).value_or(Colour{0.56, 0.58, 0.6});
  std::vector<Colour> palette;
  for (const Value& c : member(colours, "palette").items)
    if (auto col = colour_from_hex(c.text)) palette.push_back(*col);
  if (palette.empty()) palette.push_back(blotch);
  Mottle skin_pattern = mottle(skin, blotch, 0.42, 0.12, mix_seed(seed, 3));
  skin_pattern.outline = outline;
  skin_pattern.outline_width = 0.07;

  // The high central disk: a flattened sphere.
  const NodeId disk_ball = add_primitive(tree, Point{{0, 0, 0}, {Kernel::wyvill, disk_r}}, pointer_append(ptr, "disk"), skin_pattern);
  cx.primitives += 1;
  const NodeId disk_id = add_node(tree, Affine::compose({0, disk_h / 2, 0}, {0, 0, 0}, {1, disk_h / (2 * disk_r), 1}),
                                  {disk_ball}, pointer_append(ptr, "disk") + "/shape");

  // The arms: cones rotated into the X-Z plane, on a circle of radius r inside the disk.
  const double circle_r = 0.3 * disk_r;
  const double arm_y = 0.42 * disk_h;
  std::vector<ArmFrame> frames;
  std::vector<NodeId> arm_ids;
  for (int i = 0; i < count; ++i) {
    const std::string armp = pointer_append(ap, "arm") + "/" + std::to_string(i);
    ArmFrame f;
    const double theta = (angles.empty() ? 360.0 * i / count : angles[static_cast<std::size_t>(i)]) * kDeg;
    f.length = (lengths.empty() ? length : lengths[static_cast<std::size_t>(i)]) - circle_r;
    f.base_radius = base_r;
    f.tip_radius = tip_r;
    const double support = base_r / kernel_iso_fraction(Kernel::wyvill) * (1.0 + 0.6 * webbing);
    NodeId arm = add_primitive(tree, Cone{{0, 0, 0}, {0, f.length, 0}, base_r, tip_r, Kernel::wyvill, support}, armp, skin_pattern);
    cx.primitives += 1;
    // The cross-section is wider than tall.
    f.flatten = Affine::compose({0, 0, 0}, {0, 0, 0}, {1, 1, flatten});
    arm = add_node(tree, f.flatten, {arm}, armp + "/flatten");
    // The tip turns upward over the last part of the arm.
    const double lift_lo = 0.5 * f.length;
    f.tip = Bend{tip_lift * kDeg / (f.length - lift_lo), lift_lo, lift_lo, f.length};
    arm = add_node(tree, f.tip, {arm}, armp + "/tip_lift");
    // A sideways bend of the leg (figure 13): a bend turned a quarter about the arm.
    f.side_in = Affine::compose({0, 0, 0}, {0, -90, 0}, {1, 1, 1});
    f.side_out = Affine::compose({0, 0, 0}, {0, 90, 0}, {1, 1, 1});
    f.side = Bend{leg_bend * kDeg / f.length, 0, 0, f.length};
    if (leg_bend != 0) {
      arm = add_node(tree, f.side_in, {arm}, armp + "/bend_in");
      arm = add_node(tree, f.side, {arm}, armp + "/bend");
      arm = add_node(tree, f.side_out, {arm}, armp + "/bend_out");
    }
    const vec3 dir{std::cos(theta), 0, std::sin(theta)};
    const vec3 up{0, 1, 0};
    f.place = Affine::from_matrix(frame_matrix(circle_r * dir + vec3(0, arm_y, 0), glm::cross(dir, up), dir, up));
    arm = add_node(tree, f.place, {arm}, armp + "/place");
    arm_ids.push_back(arm);
    frames.push_back(f);
    Feature tip_feature{cx.item_name, "arm", i, f.to_world({0, f.length, 0}), dir, tip_r};
    tip_feature.length = f.length + circle_r;
    tip_feature.angle_degrees = theta / kDeg;
    cx.features.push_back(tip_feature);
  }

  // The smooth body: disk and arms, each arm blending with the disk and its two neighbours.
  std::vector<NodeId> body_children{disk_id};
  body_children.insert(body_children.end(), arm_ids.begin(), arm_ids.end());
  ControlledBlend graph;
  for (int i = 0; i < count; ++i) {
    graph.edges.emplace_back(0u, static_cast<std::uint32_t>(1 + i));
    graph.edges.emplace_back(static_cast<std::uint32_t>(1 + i), static_cast<std::uint32_t>(1 + (i + 1) % count));
  }
  ControlledBlend body_graph = graph;
  body_graph.prepare(body_children.size());
  const NodeId smooth = add_node(tree, body_graph, body_children, ptr + "/body");
  const FieldFunction body_field = [&tree, smooth](vec3 p) { return evaluate(tree, smooth, p); };

  // Bumps: point primitives moved onto the surface, then pushed in by a seeded offset.
  const std::string layout = text(bumps, "layout", "grid");
  Pcg32 bump_rng(seed, 33);
  SurfaceSearchSettings ss;
  ss.step = 0.2 * tip_r;
  ss.fallback_direction = {0, 1, 0};
  auto place_bump = [&](vec3 start, int group, std::vector<NodeId>& out, const std::string& origin) {
    const auto hit = find_surface(body_field, start, ss);
    if (!hit) return false;
    const double depth = bump_rng.uniform(0.0, inset_max) * bump_r;
    const double radius = bump_r * bump_rng.uniform(0.8, 1.2);
    const Colour c = palette[bump_rng.below(static_cast<std::uint32_t>(palette.size()))];
    const vec3 centre = hit->point - depth * hit->normal;
    out.push_back(add_primitive(tree, Point{centre, {Kernel::wyvill, radius}}, origin, std::nullopt, c));
    ++cx.primitives;
    Feature f{cx.item_name, "bump", group, centre, hit->normal, radius};
    f.depth = depth;
    cx.features.push_back(f);
    return true;
  };
  std::vector<std::vector<NodeId>> groups(static_cast<std::size_t>(count));
  std::vector<NodeId> centre_bumps;
  if (layout == "grid") {
    const double spacing = 1.0 / std::sqrt(density);
    const double phi_max = 100.0 * kDeg;  // the upper side of the arm: its underside hides the tube feet
    for (int i = 0; i < count; ++i) {
      const ArmFrame& f = frames[static_cast<std::size_t>(i)];
      const double y0 = std::max(0.0, 0.45 * disk_r - circle_r);
      double area = 0.0;
      const std::size_t first = cx.features.size();
      int row = 0;
      for (double y = y0 + 0.5 * spacing; y < f.length - 0.25 * spacing; y += spacing, ++row) {
        const double r = f.base_radius + (f.tip_radius - f.base_radius) * y / f.length;
        // Arc across the top of the flattened cross-section (an ellipse's arc, by segments).
        double arc = 0.0;
        const int steps = 32;
        for (int k = 0; k < steps; ++k) {
          const double a0 = -phi_max + 2 * phi_max * k / steps, a1 = -phi_max + 2 * phi_max * (k + 1) / steps;
          arc += std::hypot(r * (std::sin(a1) - std::sin(a0)), r * flatten * (std::cos(a1) - std::cos(a0)));
        }
        area += arc * spacing;
        const int across = std::max(1, static_cast<int>(std::lround(arc / spacing)));
        const double shift = (row % 2) * 0.5;  // alternate rows offset: a staggered grid
        for (int k = 0; k < across; ++k) {
          const double u = (k + 0.5 + shift) / (across + (row % 2 ? 0.5 : 0.0));
          const double phi = -phi_max + 2 * phi_max * std::clamp(u, 0.0, 1.0);
          const vec3 local{r * std::sin(phi), y, r * std::cos(phi)};
          place_bump(f.to_world(local), i, groups[static_cast<std::size_t>(i)],
                     pointer_append(bp, "grid") + "/" + std::to_string(i) + "/" + std::to_string(groups[static_cast<std::size_t>(i)].size()));
        }
      }
      if (cx.features.size() > first) cx.features[first].area = area;
    }
  } else if (layout == "centre") {
    const int n = static_cast<int>(number(bumps, "count", 14));
    for (int k = 0; k < n; ++k) {
      const double a = bump_rng.uniform(0.0, 2 * kPi), rho = disk_r * 0.85 * std::sqrt(bump_rng.uniform());
      place_bump({rho * std::cos(a), disk_h + 1.0, rho * std::sin(a)}, -1, centre_bumps,
                 pointer_append(bp, "centre") + "/" + std::to_string(k));
    }
  }

  // Bumps blend with each other and, by controlled blending, with their own arm and the
  // disk only: the arms' shape stays clear and the texture shows.
  std::vector<NodeId> children = body_children;
  for (int i = 0; i < count; ++i) {
    if (groups[static_cast<std::size_t>(i)].empty()) continue;
    const auto g = static_cast<std::uint32_t>(children.size());
    children.push_back(add_node(tree, Sum{}, groups[static_cast<std::size_t>(i)], pointer_append(bp, "grid") + "/" + std::to_string(i)));
    graph.edges.emplace_back(g, static_cast<std::uint32_t>(1 + i));
    graph.edges.emplace_back(g, 0u);
  }
  if (!centre_bumps.empty()) {
    const auto g = static_cast<std::uint32_t>(children.size());
    children.push_back(add_node(tree, Sum{}, centre_bumps, pointer_append(bp, "centre")));
    graph.edges.emplace_back(g, 0u);
  }
  if (children.size() == body_children.size()) return smooth;
  graph.prepare(children.size());
  return add_node(tree, graph, children, ptr);
}

}  // namespace reef::compiler
