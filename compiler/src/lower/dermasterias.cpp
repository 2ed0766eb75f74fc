#include "reef/compiler/lower/dermasterias.hpp"

#include <cmath>
#include <stdexcept>

#include "reef/attr/random.hpp"
#include "reef/compiler/lower/access.hpp"
#include "reef/compiler/lower/builder.hpp"
#include "reef/eval/evaluate.hpp"
#include "reef/search/surface_search.hpp"

namespace reef::compiler {

namespace {

constexpr double kDeg = kPi / 180.0;

// The validator fills every default the schema gives before a spec is lowered, so the
// star reads its values from the schema alone: a key it cannot find is a bug, never a
// second default that could drift from the schema's.
const Value& filled(const Value& v, std::string_view key) {
  const Value& m = member(v, key);
  if (m.type == Value::Type::null)
    throw std::logic_error("dermasterias_imbricata: '" + std::string(key) + "' has no schema default");
  return m;
}
double need(const Value& v, std::string_view key) { return filled(v, key).number; }
double need_varying(const Value& v, std::string_view key, Pcg32& rng) {
  filled(v, key);
  return varying(v, key, rng, 0.0);
}
Colour need_colour(const Value& v, std::string_view key) {
  const auto c = colour_from_hex(filled(v, key).text);
  if (!c) throw std::logic_error("dermasterias_imbricata: '" + std::string(key) + "' is not a colour");
  return *c;
}
// The lowest and highest value a number or {min, max} can take.
std::pair<double, double> extent(const Value& v, std::string_view key) {
  const Value& m = filled(v, key);
  if (m.type == Value::Type::mapping) return {number(m, "min"), number(m, "max")};
  return {m.number, m.number};
}

// One arm's chain of warps, kept so bump positions can be carried through it.
struct ArmFrame {
  Affine flatten, side_in, side_out, place;
  Bend tip, side;
  double length = 0, base_radius = 0, tip_radius = 0, lift_start = 0, tip_lift = 0, bend = 0, angle = 0;
  vec3 to_world(vec3 p) const {
    p = reef::to_world(flatten, p);
    p = reef::to_world(tip, p);
    p = reef::to_world(side_out, reef::to_world(side, reef::to_world(side_in, p)));
    return reef::to_world(place, p);
  }
};

}  // namespace

NodeId lower_dermasterias(LowerContext& cx, const Value& spec, const std::string& ptr) {
  Tree& tree = cx.tree;
  const std::uint64_t seed = mix_seed(cx.seed, static_cast<std::uint64_t>(need(spec, "seed")) + 0xde57);
  Pcg32 shape_rng(seed, 21);  // draws the star-wide shape parameters, in a fixed order
  const Value& arms = filled(spec, "arms");
  const Value& disk = filled(spec, "disk");
  const Value& bumps = filled(spec, "bumps");
  const Value& colours = filled(spec, "colours");
  const std::string ap = pointer_append(ptr, "arms"), bp = pointer_append(ptr, "bumps");
  auto semantic = [&](const Value& where, const std::string& pointer, const std::string& message) {
    cx.diagnostics.error(DiagnosticCode::semantic, where.position, pointer, message).token = where.is_written_scalar();
  };

  const int count = static_cast<int>(need(arms, "count"));
  const double flatten = need_varying(arms, "flatten", shape_rng);
  const double webbing = need_varying(arms, "webbing", shape_rng);
  const double disk_r = need_varying(disk, "radius", shape_rng);
  const double disk_h = need_varying(disk, "height", shape_rng);
  const double bump_r = need_varying(bumps, "radius", shape_rng);
  const double density = need_varying(bumps, "density", shape_rng);
  const double inset_max = need_varying(bumps, "inset", shape_rng);
  const Value& madreporite = filled(disk, "madreporite");
  const double mad_r = need(madreporite, "radius"), mad_offset = need(madreporite, "offset");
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
  // Every arm draws its own values from a range: the checks hold for any draw.
  const auto [tip_lo, tip_hi] = extent(arms, "tip_radius");
  const auto [base_lo, base_hi] = extent(arms, "base_radius");
  const auto [len_lo, len_hi] = extent(arms, "length");
  const double disk_r_hi = extent(disk, "radius").second;
  (void)base_hi;
  if (tip_hi >= base_lo)
    semantic(member(arms, "tip_radius"), pointer_append(ap, "tip_radius"), "an arm's tip must be narrower than its base");
  const double min_length = lengths.empty() ? len_lo : *std::min_element(lengths.begin(), lengths.end());
  if (min_length <= disk_r_hi + tip_hi)
    semantic(member(arms, "length"), pointer_append(ap, "length"),
             "the arms must reach past the disk: length " + format_number(min_length) + " is not beyond the disk radius " +
                 format_number(disk_r_hi));
  if (cx.diagnostics.has_errors()) return add_node(tree, Sum{}, {}, ptr);

  const Colour skin = need_colour(colours, "skin");
  const Colour blotch = need_colour(colours, "blotch");
  const Colour outline = need_colour(colours, "outline");
  const Colour oral = need_colour(colours, "oral");
  const Colour mad_colour = need_colour(colours, "madreporite");
  std::vector<Colour> palette;
  for (const Value& c : filled(colours, "palette").items)
    if (auto col = colour_from_hex(c.text)) palette.push_back(*col);
  if (palette.empty()) palette.push_back(blotch);
  Mottle skin_pattern = mottle(skin, blotch, 0.42, 0.12, mix_seed(seed, 3));
  skin_pattern.outline = outline;
  skin_pattern.outline_width = 0.07;

  // Two fields for one body. The broad one (wide supports) gives the body its shape: the
  // high disk, the arms and the webbing between them. The bumps blend with a thin skin
  // instead: the same disk and arm surfaces with a short support, so that a bump's field
  // is most of the field at its top (its colour shows) and its skirt hardly lifts the
  // skin around it (it stands out instead of merging into even cobbles).
  const double skin_depth = 0.7 * bump_r;  // how far the thin skin's field reaches out, cm
  const double iso = kernel_iso_fraction(Kernel::wyvill);
  const double arm_height = 2.0 * flatten;  // vertical scale of a round cone: half of it stands above the substrate

  // The high central disk: a sphere centred on the substrate, squashed to the disk's
  // height; the substrate cuts its lower half away below.
  auto make_disk = [&](double support, double height, const std::string& origin) {
    const NodeId ball = add_primitive(tree, Cone{{0, 0, 0}, {0, 0, 0}, disk_r, disk_r, Kernel::wyvill, support}, origin, skin_pattern);
    cx.primitives += 1;
    return add_node(tree, Affine::compose({0, 0, 0}, {0, 0, 0}, {1, height / disk_r, 1}), {ball}, origin + "/shape");
  };
  const NodeId disk_id = make_disk(disk_r / iso, disk_h, pointer_append(ptr, "disk"));

  // The arms: cones rotated into the X-Z plane, on a circle of radius r inside the disk,
  // their axes on the substrate. Each arm draws its own length, widths, lift and bend.
  const double circle_r = 0.3 * disk_r;
  std::vector<ArmFrame> frames;
  std::vector<NodeId> arm_ids;
  for (int i = 0; i < count; ++i) {
    Pcg32 arm_rng(seed, 100 + static_cast<std::uint64_t>(i));
    ArmFrame f;
    const double length = need_varying(arms, "length", arm_rng);
    f.base_radius = need_varying(arms, "base_radius", arm_rng);
    f.tip_radius = need_varying(arms, "tip_radius", arm_rng);
    f.tip_lift = need_varying(arms, "tip_lift", arm_rng);
    f.bend = need_varying(arms, "bend", arm_rng);
    f.angle = angles.empty() ? 360.0 * i / count : angles[static_cast<std::size_t>(i)];
    f.length = (lengths.empty() ? length : lengths[static_cast<std::size_t>(i)]) - circle_r;
    // The cross-section is a dome: a flattened round cone whose lower half the substrate cuts.
    f.flatten = Affine::compose({0, 0, 0}, {0, 0, 0}, {1, 1, arm_height});
    // The tip turns upward over the last part of the arm.
    f.lift_start = 0.55 * f.length;
    f.tip = Bend{f.tip_lift * kDeg / (f.length - f.lift_start), f.lift_start, f.lift_start, f.length};
    // A sideways bend of the leg (figure 13): a bend turned a quarter about the arm.
    f.side_in = Affine::compose({0, 0, 0}, {0, -90, 0}, {1, 1, 1});
    f.side_out = Affine::compose({0, 0, 0}, {0, 90, 0}, {1, 1, 1});
    f.side = Bend{f.bend * kDeg / f.length, 0, 0, f.length};
    const double theta = f.angle * kDeg;
    const vec3 dir{std::cos(theta), 0, std::sin(theta)};
    const vec3 up{0, 1, 0};
    f.place = Affine::from_matrix(frame_matrix(circle_r * dir, glm::cross(dir, up), dir, up));
    frames.push_back(f);
    Feature tip_feature{cx.item_name, "arm", i, f.to_world({0, f.length, 0}), dir, f.tip_radius};
    tip_feature.length = f.length + circle_r;
    tip_feature.angle_degrees = f.angle;
    cx.features.push_back(tip_feature);
  }
  auto make_arm = [&](const ArmFrame& f, double support, const std::string& armp) {
    NodeId arm = add_primitive(tree, Cone{{0, 0, 0}, {0, f.length, 0}, f.base_radius, f.tip_radius, Kernel::wyvill, support}, armp,
                               skin_pattern);
    cx.primitives += 1;
    arm = add_node(tree, f.flatten, {arm}, armp + "/flatten");
    arm = add_node(tree, f.tip, {arm}, armp + "/tip_lift");
    if (f.bend != 0) {
      arm = add_node(tree, f.side_in, {arm}, armp + "/bend_in");
      arm = add_node(tree, f.side, {arm}, armp + "/bend");
      arm = add_node(tree, f.side_out, {arm}, armp + "/bend_out");
    }
    return add_node(tree, f.place, {arm}, armp + "/place");
  };
  for (int i = 0; i < count; ++i) {
    const ArmFrame& f = frames[static_cast<std::size_t>(i)];
    arm_ids.push_back(make_arm(f, f.base_radius / iso * (1.0 + 0.6 * webbing), pointer_append(ap, "arm") + "/" + std::to_string(i)));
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
  // The body's upper surface above (x, z): a march up from the substrate, then the search.
  SurfaceSearchSettings ss;
  ss.step = 0.2 * std::min(tip_lo, bump_r);
  ss.fallback_direction = {0, 1, 0};
  auto top_start = [&](double x, double z) {
    double y = 0.0;
    while (y < 50.0 && body_field({x, y, z}).value >= kIso) y += 0.05;
    return vec3{x, y, z};
  };

  // Bumps: point primitives moved onto the surface, then pushed in by a seeded offset.
  const std::string layout = text(bumps, "layout");
  Pcg32 bump_rng(seed, 33);
  // Two bumps closer than `spacing` times their radii run into one lump whose top shows
  // neither colour: a bump too close to one already placed is made smaller, or left out
  // when it would be under 0.7 of the bump radius.
  std::vector<std::pair<vec3, double>> placed;
  auto room = [&](vec3 p, double radius, double spacing) {
    for (const auto& [q, r] : placed) radius = std::min(radius, glm::length(p - q) / spacing - r);
    return radius;
  };
  auto place_bump = [&](vec3 start, int group, std::vector<NodeId>& out, const std::string& origin, double spacing) {
    const auto hit = find_surface(body_field, start, ss);
    if (!hit) return false;
    const double depth = bump_rng.uniform(0.0, inset_max) * bump_r;
    const double radius = room(hit->point, bump_r * bump_rng.uniform(0.8, 1.2), spacing);
    const Colour c = palette[bump_rng.below(static_cast<std::uint32_t>(palette.size()))];
    const vec3 centre = hit->point - depth * hit->normal;
    if (radius < 0.7 * bump_r) return false;
    placed.emplace_back(hit->point, radius);
    out.push_back(add_primitive(tree, Point{centre, {Kernel::wyvill, radius}}, origin, std::nullopt, c));
    ++cx.primitives;
    Feature f{cx.item_name, "bump", group, centre, hit->normal, radius};
    f.depth = depth;
    cx.features.push_back(f);
    return true;
  };
  // The madreporite: a small light button on the disk's upper side, off centre between
  // the first two arms.
  std::vector<NodeId> mad_ids;
  if (mad_r > 0) {
    const double a = (frames[0].angle + 0.5 * (angles.empty() ? 360.0 / count : frames[1].angle - frames[0].angle)) * kDeg;
    const double rho = mad_offset * disk_r;
    if (const auto hit = find_surface(body_field, top_start(rho * std::cos(a), rho * std::sin(a)), ss)) {
      const vec3 centre = hit->point - 0.3 * mad_r * hit->normal;
      mad_ids.push_back(add_primitive(tree, Point{centre, {Kernel::wyvill, mad_r}}, pointer_append(pointer_append(ptr, "disk"), "madreporite"),
                                      std::nullopt, mad_colour));
      ++cx.primitives;
      placed.emplace_back(hit->point, mad_r);  // bumps keep clear of it
      Feature f{cx.item_name, "madreporite", -1, centre, hit->normal, mad_r};
      f.depth = 0.3 * mad_r;
      cx.features.push_back(f);
    }
  }

  std::vector<std::vector<NodeId>> groups(static_cast<std::size_t>(count));
  std::vector<NodeId> centre_bumps;
  if (layout == "grid") {
    const double spacing = 1.0 / std::sqrt(density);
    const double phi_max = 75.0 * kDeg;  // the upper side of the arm: the oral side lies on the substrate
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
          arc += std::hypot(r * (std::sin(a1) - std::sin(a0)), r * arm_height * (std::cos(a1) - std::cos(a0)));
        }
        area += arc * spacing;
        const int across = std::max(1, static_cast<int>(std::lround(arc / spacing)));
        const double shift = (row % 2) * 0.5;  // alternate rows offset: a staggered grid
        for (int k = 0; k < across; ++k) {
          const double u = (k + 0.5 + shift) / (across + (row % 2 ? 0.5 : 0.0));
          const double phi = -phi_max + 2 * phi_max * std::clamp(u, 0.0, 1.0);
          const vec3 local{r * std::sin(phi), y, r * std::cos(phi)};
          place_bump(f.to_world(local), i, groups[static_cast<std::size_t>(i)],
                     pointer_append(bp, "grid") + "/" + std::to_string(i) + "/" + std::to_string(groups[static_cast<std::size_t>(i)].size()), 0.85);
        }
      }
      if (cx.features.size() > first) cx.features[first].area = area;
    }
  } else if (layout == "centre") {
    const int n = static_cast<int>(need(bumps, "count"));
    // Random angles and radii, drawn again (up to 50 times) where a bump would land on another.
    for (int k = 0; k < n; ++k)
      for (int attempt = 0; attempt < 50; ++attempt) {
        const double a = bump_rng.uniform(0.0, 2 * kPi), rho = disk_r * 0.85 * std::sqrt(bump_rng.uniform());
        if (place_bump(top_start(rho * std::cos(a), rho * std::sin(a)), -1, centre_bumps,
                       pointer_append(bp, "centre") + "/" + std::to_string(centre_bumps.size()), 1.2))
          break;
      }
  }

  // The top node: the broad body's groups (the disk with an arm and its neighbour: the
  // web), and each bump group with the thin skin of its own arm and of the disk. Bumps
  // never blend with another arm.
  std::vector<NodeId> children = body_children;
  const bool any_bumps = !centre_bumps.empty() || !mad_ids.empty() ||
                         std::any_of(groups.begin(), groups.end(), [](const auto& g) { return !g.empty(); });
  NodeId blended = smooth;
  if (any_bumps) {
    const auto skin_disk = static_cast<std::uint32_t>(children.size());
    // The disk's skin is as high as the body's top, which the arms' fields raise above the disk's own.
    const double skin_h = top_start(0, 0).y;
    children.push_back(make_disk(skin_depth / (1.0 - iso) * disk_r / skin_h, skin_h, pointer_append(ptr, "disk") + "/skin"));
    for (int i = 0; i < count; ++i) {
      const auto& group = groups[static_cast<std::size_t>(i)];
      if (group.empty()) continue;
      const std::string armp = pointer_append(ap, "arm") + "/" + std::to_string(i);
      const auto skin_arm = static_cast<std::uint32_t>(children.size());
      children.push_back(make_arm(frames[static_cast<std::size_t>(i)], skin_depth / (1.0 - iso) / arm_height, armp + "/skin"));
      const auto g = static_cast<std::uint32_t>(children.size());
      children.push_back(add_node(tree, Sum{}, group, pointer_append(bp, "grid") + "/" + std::to_string(i)));
      graph.edges.emplace_back(skin_arm, skin_disk);
      graph.edges.emplace_back(g, skin_arm);
      graph.edges.emplace_back(g, skin_disk);
    }
    if (!centre_bumps.empty()) {
      const auto g = static_cast<std::uint32_t>(children.size());
      children.push_back(add_node(tree, Sum{}, centre_bumps, pointer_append(bp, "centre")));
      graph.edges.emplace_back(g, skin_disk);
    }
    if (!mad_ids.empty()) {
      const auto g = static_cast<std::uint32_t>(children.size());
      children.push_back(mad_ids[0]);
      graph.edges.emplace_back(g, skin_disk);
    }
    graph.prepare(children.size());
    blended = add_node(tree, graph, children, ptr + "/blend");
  }

  // The oral side lies flat on the substrate (y = 0): a smooth intersection (Ricci with a
  // negative exponent) of the star with the half-space above y = 0, which is the inside of
  // a sphere of radius 1 km resting on the substrate (under 1e-3 mm from the plane across
  // the star). Its field is the offset form of a cone primitive with a short support, so
  // it is steep at the substrate and the rim rounds over a few millimetres instead of
  // creasing; and the mesher's sizing, which reads each primitive's radius, asks for no
  // finer triangles because of it.
  const double ground_r = 1e5, ground_support = 1.0;
  const NodeId above = add_primitive(tree, Cone{{0, ground_r, 0}, {0, ground_r, 0}, ground_r, ground_r, Kernel::wyvill, ground_support},
                                     ptr + "/substrate", std::nullopt, oral);
  cx.primitives += 1;
  return add_node(tree, RicciBlend{-8.0}, {blended, above}, ptr);
}

}  // namespace reef::compiler
