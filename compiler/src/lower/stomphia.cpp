#include "reef/compiler/lower/stomphia.hpp"

#include <cmath>

#include "reef/attr/noise.hpp"
#include "reef/attr/random.hpp"
#include "reef/compiler/lower/access.hpp"
#include "reef/compiler/lower/builder.hpp"
#include "reef/compiler/lower/phyllotaxis.hpp"
#include "reef/eval/evaluate.hpp"
#include "reef/search/surface_search.hpp"

namespace reef::compiler {

namespace {

struct Palette {
  Colour column, column_patch, disk, disk_patch, tentacle, ring, spot, mouth;
};

Colour colour_or(const Value& v, std::string_view key, Colour fallback) {
  return colour_from_hex(text(v, key)).value_or(fallback);
}

Palette palette_of(const Value& c) {
  return {colour_or(c, "column", {0.96, 0.79, 0.65}), colour_or(c, "column_patch", {0.9, 0.4, 0.18}),
          colour_or(c, "disk", {0.95, 0.87, 0.78}),   colour_or(c, "disk_patch", {0.92, 0.48, 0.23}),
          colour_or(c, "tentacle", {0.97, 0.95, 0.93}), colour_or(c, "ring", {0.89, 0.34, 0.18}),
          colour_or(c, "spot", {1, 1, 1}),              colour_or(c, "mouth", {0.72, 0.28, 0.16})};
}

// The translucent parts (paper, section 3.1: tentacles "white or transparent", the disk
// "circular and transparent"); the column and base stay opaque, untagged.
Material translucent(const std::string& name, double transmission, double thickness, Colour tint) {
  return {name, transmission, thickness, 1.37, 0.3, tint, 4.0 * thickness};
}

}  // namespace

NodeId lower_stomphia(LowerContext& cx, const Value& spec, const std::string& ptr) {
  Tree& tree = cx.tree;
  const std::uint64_t seed = mix_seed(cx.seed, static_cast<std::uint64_t>(number(spec, "seed", 0)) + 0x57a0);
  const Value& body = member(spec, "body");
  const Value& mouth = member(spec, "mouth");
  const Value& tent = member(spec, "tentacles");
  const Palette pal = palette_of(member(spec, "colours"));
  const std::string bp = pointer_append(ptr, "body"), tp = pointer_append(ptr, "tentacles");
  auto semantic = [&](const Value& where, const std::string& pointer, const std::string& message) {
    cx.diagnostics.error(DiagnosticCode::semantic, where.position, pointer, message);
  };

  const double height = number(body, "height", 3.5);
  const double base_r = number(body, "base_radius", 2.5);
  const double disk_r = number(body, "disk_radius", 1.5);
  const double column_r = number(body, "column_radius", 1.1);
  const double irregular = number(body, "base_irregularity", 0.12);
  if (column_r >= base_r || column_r >= disk_r)
    semantic(member(body, "column_radius"), pointer_append(bp, "column_radius"),
             "the column must be narrower than both the base and the disk (paper, section 3.1): found " +
                 format_number(column_r) + ", base " + format_number(base_r) + ", disk " + format_number(disk_r));
  const double mouth_len = number(mouth, "length", 0.7), mouth_w = number(mouth, "width", 0.12);
  if (mouth_len / 2 + mouth_w >= disk_r * 0.8)
    semantic(member(mouth, "length"), pointer_append(pointer_append(ptr, "mouth"), "length"),
             "the mouth must be narrower than the disk: its half length plus width must stay within 80% of the disk radius");

  // The body: the root hierarchy, a cylinder blended with two tori (figure 5, left).
  const std::string op = pointer_append(bp, "parts");
  // The base torus is flattened into a broad adherent foot that reaches under the column.
  const double base_tube = std::max(0.3, 0.5 * (base_r - column_r) + 0.15);
  const double base_flat = 0.45;
  const double disk_tube = std::min(0.35, 0.3 * disk_r);
  const double rounding = std::min(0.4, 0.35 * column_r);
  std::vector<NodeId> parts;
  Node base_node;
  base_node.data = Circle{{0, base_tube, 0}, {0, 1, 0}, base_r - base_tube, {Kernel::wyvill, base_tube}};
  base_node.pattern = mottle(pal.column, pal.column_patch, 1.3, 0.28, mix_seed(seed, 1));
  base_node.origin = pointer_append(op, "base");
  const NodeId base_ring = tree.add(std::move(base_node));
  tree.finalise(base_ring);
  parts.push_back(add_node(tree, Affine::compose({0, 0, 0}, {0, 0, 0}, {1, base_flat, 1}), {base_ring}, pointer_append(op, "base_flatten")));
  // A slightly irregular base: lumps of seeded size around the rim.
  Pcg32 rng(seed, 11);
  const int lumps = 9;
  for (int i = 0; i < lumps && irregular > 0; ++i) {
    const double a = 2 * kPi * (i + rng.uniform(-0.3, 0.3)) / lumps;
    const double rr = base_r - base_tube * rng.uniform(0.6, 1.1);
    Node lump;
    lump.data = Point{{rr * std::cos(a), base_tube * base_flat * 0.8, rr * std::sin(a)},
                      {Kernel::wyvill, base_tube * base_flat * irregular * rng.uniform(5.0, 8.0)}};
    lump.pattern = mottle(pal.column, pal.column_patch, 1.3, 0.28, mix_seed(seed, 1));
    lump.origin = pointer_append(op, "base_lump") + "/" + std::to_string(i);
    parts.push_back(tree.add(std::move(lump)));
  }
  Node column;
  column.data = Cylinder{{0, rounding, 0}, {0, 1, 0}, column_r - rounding, height - 2 * rounding, {Kernel::wyvill, rounding}};
  column.pattern = mottle(pal.column, pal.column_patch, 1.1, 0.22, mix_seed(seed, 2));
  column.origin = pointer_append(op, "column");
  parts.push_back(tree.add(std::move(column)));
  Node disk;
  disk.data = Circle{{0, height - disk_tube, 0}, {0, 1, 0}, disk_r - disk_tube, {Kernel::wyvill, disk_tube}};
  disk.pattern = mottle(pal.disk, pal.disk_patch, 1.6, 0.3, mix_seed(seed, 3));
  disk.origin = pointer_append(op, "disk");
  disk.material = translucent("oral_disk", 0.4, 2 * disk_tube, pal.disk);
  parts.push_back(tree.add(std::move(disk)));
  for (NodeId id : parts) tree.finalise(id);
  cx.primitives += parts.size() + 1;
  const NodeId body_sum = add_node(tree, Sum{}, parts, bp);

  // The mouth: a CSG hierarchy taking a line primitive from the body (figure 5, right).
  Node slit;
  slit.data = Segment{{-mouth_len / 2, height + 0.25 * mouth_w, 0}, {mouth_len / 2, height + 0.25 * mouth_w, 0},
                      {Kernel::wyvill, mouth_w}};
  slit.colour = pal.mouth;
  slit.origin = pointer_append(pointer_append(ptr, "mouth"), "slit");
  const NodeId slit_id = tree.add(std::move(slit));
  tree.finalise(slit_id);
  const NodeId with_mouth = add_node(tree, Difference{}, {body_sum, slit_id}, pointer_append(ptr, "mouth"));

  // Tentacles: the third layer, placed on the disk plane by phyllotaxis.
  std::vector<int> cycles;
  // .number, not .integer: the schema's integers include 6.0, whose .integer is 0.
  for (const Value& c : member(tent, "cycles").items) cycles.push_back(static_cast<int>(c.number));
  int total = 0;
  for (int c : cycles) total += c;
  if (total < 1 || total > 200)
    semantic(member(tent, "cycles"), pointer_append(tp, "cycles"),
             "the tentacle cycles add up to " + std::to_string(total) + ", expected 1 to 200");
  const Value& div = member(tent, "divergence_angle");
  const double divergence = div.type == Value::Type::string ? kGoldenAngleDegrees : div.number;
  const double len_outer = number(tent, "length", 1.1), len_inner = number(tent, "inner_length", 1.4);
  const double r_base = number(tent, "base_radius", 0.1), r_tip = number(tent, "tip_radius", 0.035);
  const double tip_frac = number(tent, "tip_fraction", 0.3), tent_irr = number(tent, "irregularity", 0.12);
  if (r_tip > r_base)
    semantic(member(tent, "tip_radius"), pointer_append(tp, "tip_radius"), "a tentacle's tip must not be wider than its base");
  if (cx.diagnostics.has_errors()) return with_mouth;

  const int n_cycles = static_cast<int>(cycles.size());
  auto cycle_weight = [&](int c) { return n_cycles > 1 ? double(c) / (n_cycles - 1) : 1.0; };  // 1 = outermost
  PhyllotaxisSettings ps;
  ps.cycles = cycles;
  for (int c = 0; c < n_cycles; ++c) ps.radii.push_back(r_base * (1.1 - 0.25 * cycle_weight(c)));
  ps.divergence_degrees = divergence;
  ps.start_radius = disk_r - 0.5 * ps.radii.back();
  ps.min_radius = mouth_len / 2 + mouth_w;
  ps.epsilon = 0.02 * r_base;
  ps.irregularity = tent_irr;
  ps.seed = mix_seed(seed, 4);
  const PhyllotaxisResult placed = place_phyllotaxis(ps);
  if (!placed.error.empty()) {
    semantic(member(tent, "cycles"), pointer_append(tp, "cycles"),
             placed.error + "; use fewer or thinner tentacles, or a larger disk");
    return with_mouth;
  }

  const FieldFunction body_field = [&tree, with_mouth](vec3 p) { return evaluate(tree, with_mouth, p); };
  const GradientNoise noise(mix_seed(seed, 5));
  std::vector<NodeId> layer{with_mouth};
  for (const Placement& pl : placed.placements) {
    const std::string tptr = pointer_append(tp, "tentacle") + "/" + std::to_string(pl.sequence);
    Pcg32 trng(mix_seed(seed, 1000 + static_cast<std::uint64_t>(pl.sequence)), 7);
    const double w = cycle_weight(pl.cycle);
    const double irr = tent_irr * (0.4 + 0.6 * w);
    // Surface search (section 5.1, steps 1-5): from the disk plane onto the body.
    SurfaceSearchSettings ss;
    ss.step = 0.25 * r_base;
    ss.fallback_direction = {0, 1, 0};
    const auto hit = find_surface(body_field, {pl.x, height, pl.z}, ss);
    if (!hit) {
      semantic(member(tent, "cycles"), pointer_append(tp, "cycles"),
               "tentacle " + std::to_string(pl.sequence) + " found no body surface below its place on the disk");
      continue;
    }
    const vec3 n = hit->normal;
    const double length = (len_inner + (len_outer - len_inner) * w) * (1 + irr * trng.uniform(-0.5, 0.5));
    const double r0 = pl.radius / 1.0, rt = r_tip * (1 + 0.5 * irr * trng.uniform(-0.5, 0.5));
    const double sink = 0.6 * r0;  // the base sits inside the body so the two blend
    const double total_len = length + sink;
    const double joint = sink + length * (1 - tip_frac);
    const double r_joint = r0 + (rt - r0) * (joint - sink) / length;
    const double support = r0 / kernel_iso_fraction(Kernel::wyvill);

    // Bending direction: outer cycles outward and down, the innermost inward, the rest at random.
    vec3 radial{pl.x, 0, pl.z};
    radial = glm::length(radial) > 1e-9 ? glm::normalize(radial) : vec3(1, 0, 0);
    vec3 out_dir = radial - glm::dot(radial, n) * n;
    out_dir = glm::length(out_dir) > 1e-9 ? glm::normalize(out_dir) : vec3(1, 0, 0);
    const double nv = noise.at(vec3{pl.x, height, pl.z} * 1.7);
    double angle = 0, azimuth = 0;
    const int from_outside = n_cycles - 1 - pl.cycle;
    if (from_outside == 0) {
      angle = number(tent, "margin_bend", 120) * (1 + 0.25 * irr * nv);
      azimuth = 0.25 * irr * trng.uniform(-1, 1);
    } else if (pl.cycle == 0 && n_cycles > 1) {
      angle = number(tent, "inner_bend", 70) * (1 + 0.25 * irr * nv);
      azimuth = kPi + 0.2 * trng.uniform(-1, 1);
    } else if (from_outside == 1 && n_cycles >= 4) {
      angle = 0.6 * number(tent, "margin_bend", 120) * (1 + 0.3 * nv);
      azimuth = 0.6 * trng.uniform(-1, 1);
    } else {
      angle = number(tent, "random_bend", 45) * (0.3 + 0.7 * std::abs(nv) + 0.3 * trng.uniform());
      azimuth = 2 * kPi * trng.uniform();
    }
    const vec3 bend_dir = rotate_about(out_dir, n, azimuth);
    const vec3 x_axis = glm::normalize(glm::cross(n, bend_dir));
    const vec3 origin = hit->point - sink * n;

    // The two layers of a tentacle: main branch, then tip (both tapered lines).
    Node main_cone;
    main_cone.data = Cone{{0, 0, 0}, {0, joint, 0}, r0, r_joint, Kernel::wyvill, support};
    Bands bands;
    bands.base = pal.tentacle;
    const double tj = sink / joint;
    bands.bands.push_back({tj + 0.07, 0.05, pal.spot});
    bands.bands.push_back({tj + (1 - tj) * 0.42, 0.045, pal.ring});
    bands.bands.push_back({tj + (1 - tj) * 0.72, 0.045, pal.ring});
    main_cone.pattern = bands;
    main_cone.origin = tptr + "/main";
    Node tip_cone;
    tip_cone.data = Cone{{0, joint, 0}, {0, total_len, 0}, r_joint, rt, Kernel::wyvill, support};
    tip_cone.colour = pal.tentacle;
    tip_cone.origin = tptr + "/tip";
    const NodeId main_id = tree.add(std::move(main_cone));
    const NodeId tip_id = tree.add(std::move(tip_cone));
    tree.finalise(main_id);
    tree.finalise(tip_id);
    cx.primitives += 2;
    NodeId t = add_node(tree, Union{}, {main_id, tip_id}, tptr);
    // Seeded bend: angle, centre and range along the tentacle.
    const double centre = total_len * trng.uniform(0.3, 0.55);
    const double width = total_len * trng.uniform(0.55, 0.9);
    const double lo = std::max(sink, centre - width / 2), hi = std::min(total_len, centre + width / 2);
    const double rad = angle * kPi / 180.0;
    Bend bend{rad / (hi - lo), lo, lo, hi};
    // Never fold a tentacle onto itself: keep its radius inside the centre of curvature.
    if (std::abs(bend.rate) * r0 * 1.2 > 1.0) bend.rate = (bend.rate > 0 ? 1 : -1) / (1.2 * r0);
    t = add_node(tree, bend, {t}, tptr + "/bend");
    const Affine place = Affine::from_matrix(frame_matrix(origin, x_axis, n, bend_dir));
    t = add_node(tree, place, {t}, tptr + "/place");
    tree.node(t).material = translucent("tentacle", 0.7, 2 * r_base, pal.tentacle);
    layer.push_back(t);
    cx.features.push_back({cx.item_name, "tentacle_base", pl.cycle, hit->point, n, r0, length});
    const vec3 tip_local = deform(bend, vec3{0, total_len, 0});
    const vec3 tip_dir = glm::normalize(deform(bend, vec3{0, total_len, 0}) - deform(bend, vec3{0, total_len - 1e-3, 0}));
    cx.features.push_back({cx.item_name, "tentacle_tip", pl.cycle, deform(place, tip_local),
                           glm::normalize(mat3(place.forward) * tip_dir), rt, length});
  }
  NodeId creature = add_node(tree, Sum{}, layer, ptr);

  // Global deformation (figure 8): a bend of the whole anemone above its tentacles.
  const Value& gb = member(spec, "bend");
  const double bend_deg = number(gb, "angle", 0);
  const double turn_deg = number(gb, "turn", 0);
  if (bend_deg == 0 && turn_deg == 0) return creature;
  const std::string gp = pointer_append(ptr, "bend");
  // Moves the features with every warp added here, the last added outermost.
  auto move_features = [&](auto&& forward) {
    for (Feature& f : cx.features) {
      if (f.item != cx.item_name) continue;
      const vec3 moved = forward(f.position);
      f.direction = glm::normalize(forward(f.position + 1e-4 * f.direction) - moved);
      f.position = moved;
    }
  };
  // The tightest curl that never folds the column: centre of curvature 1.4 radii away.
  const double tightest = 1.4 * column_r;
  double top = height - 2 * disk_tube - 0.1;  // the bends stop below the disk, which moves rigidly
  if (turn_deg != 0) {
    // The top of the column bends aside (towards +x) so that the crown looks past the
    // column once the curl below has brought it round: a plain 270 degree curl faces it.
    const double length = std::abs(turn_deg) * kPi / 180.0 * tightest;
    const double t_lo = top - length;
    if (t_lo <= 2 * base_tube * base_flat + 0.1) {
      semantic(member(gb, "turn"), pointer_append(gp, "turn"),
               "a turn of " + format_number(turn_deg) + " degrees needs a column at least " +
                   format_number(length + (height - top) + 2 * base_tube * base_flat + 0.1) + " cm tall; this one is " +
                   format_number(height) + " cm");
      return creature;
    }
    const Bend turn{turn_deg * kPi / 180.0 / length, t_lo, t_lo, top};
    // Barr's bend goes towards +z: a quarter turn about y on either side sends it to +x.
    const Affine aside = Affine::compose({0, 0, 0}, {0, 90, 0}, {1, 1, 1});
    const Affine back = Affine::from_matrix(aside.inverse);
    creature = add_node(tree, back, {creature}, pointer_append(gp, "turn_in"));
    creature = add_node(tree, turn, {creature}, pointer_append(gp, "turn"));
    creature = add_node(tree, aside, {creature}, pointer_append(gp, "turn_out"));
    const auto turned = [&](vec3 p) { return deform(aside, deform(turn, deform(back, p))); };
    // The curl below must stay clear of the turned crown: it ends a crown's reach under it.
    double reach = disk_r;
    for (const Feature& f : cx.features)
      if (f.item == cx.item_name) reach = std::max(reach, glm::length(f.position - vec3(0, height, 0)));
    move_features(turned);
    top = std::min(t_lo, turned(vec3(0, height, 0)).y - reach - 0.2);
  }
  if (bend_deg != 0) {
    // The curl: by default the tightest, or a wider one. Base and disk move rigidly, and
    // the column below the curl stays upright.
    const double curl = std::max(tightest, number(gb, "radius", 0));
    const double hi = top;
    const double lo = std::max(2 * base_tube * base_flat + 0.1, hi - std::abs(bend_deg) * kPi / 180.0 * curl);
    const double wanted = number(gb, "radius", 0);
    if (wanted > 0 && (hi - lo) < std::abs(bend_deg) * kPi / 180.0 * wanted * (1 - 1e-9)) {
      semantic(member(gb, "radius"), pointer_append(gp, "radius"),
               "a curl of radius " + format_number(wanted) + " through " + format_number(bend_deg) +
                   " degrees needs a column at least " +
                   format_number(std::abs(bend_deg) * kPi / 180.0 * wanted + (height - hi) + lo) + " cm tall; this one is " +
                   format_number(height) + " cm (make the column taller or the radius smaller)");
      return creature;
    }
    const double rate = bend_deg * kPi / 180.0 / (hi - lo);
    // A column too short for the curl leaves an empty or reversed range (an infinite rate).
    const bool no_range = !(hi > lo);
    if (no_range || std::abs(rate) * column_r * 1.15 >= 1.0)
      semantic(member(gb, "angle"), pointer_append(gp, "angle"),
               "a bend of " + format_number(bend_deg) + " degrees would fold this column onto itself: it needs a column at least " +
                   format_number(std::abs(bend_deg) * kPi / 180.0 * 1.15 * column_r + (height - hi) + lo) +
                   " cm tall for its radius (make the column taller or thinner)");
    if (no_range) return creature;
    const Bend whole{rate, lo, lo, hi};
    creature = add_node(tree, whole, {creature}, gp);
    move_features([&](vec3 p) { return deform(whole, p); });
  }
  return creature;
}

}  // namespace reef::compiler
