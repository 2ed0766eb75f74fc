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
          colour_or(c, "tentacle", {0.91, 0.84, 0.776}), colour_or(c, "ring", {0.89, 0.34, 0.18}),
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
    cx.diagnostics.error(DiagnosticCode::semantic, where.position, pointer, message).token = where.is_written_scalar();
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
  const double mouth_len = number(mouth, "length", 0.7), mouth_w = number(mouth, "width", 0.14);
  const double mouth_depth = number(mouth, "depth", 0.3);
  if (mouth_len / 2 + mouth_w >= disk_r * 0.8)
    semantic(member(mouth, "length"), pointer_append(pointer_append(ptr, "mouth"), "length"),
             "the mouth must be narrower than the disk: its half length plus width must stay within 80% of the disk radius");
  if (mouth_depth >= height * 0.5)
    semantic(member(mouth, "depth"), pointer_append(pointer_append(ptr, "mouth"), "depth"),
             "the mouth slit must stay in the upper half of the column: depth " + format_number(mouth_depth) +
                 " cm, column " + format_number(height) + " cm");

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
  // The line's round cross-section is stretched downward into a slit `width` across at
  // the disk and `depth` deep, centred on the top of the disk where the axis meets it.
  double disk_top = height;
  {
    double lo = height - disk_tube, hi = height + disk_tube;  // inside, outside
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (evaluate(tree, body_sum, {0, mid, 0}).value > kIso ? lo : hi) = mid;
    }
    disk_top = 0.5 * (lo + hi);
  }
  const double half_w = 0.5 * mouth_w;
  Node slit;
  slit.data = Segment{{-(mouth_len / 2 - half_w), 0, 0}, {mouth_len / 2 - half_w, 0, 0}, {Kernel::wyvill, half_w}};
  slit.colour = pal.mouth;
  slit.origin = pointer_append(pointer_append(ptr, "mouth"), "slit");
  const NodeId slit_id = tree.add(std::move(slit));
  tree.finalise(slit_id);
  const NodeId slit_shape = add_node(tree, Affine::compose({0, disk_top, 0}, {0, 0, 0}, {1, mouth_depth / half_w, 1}),
                                     {slit_id}, pointer_append(pointer_append(ptr, "mouth"), "slit_shape"));
  const NodeId with_mouth = add_node(tree, Difference{}, {body_sum, slit_shape}, pointer_append(ptr, "mouth"));
  cx.features.push_back({cx.item_name, "mouth", 0, {0, disk_top, 0}, {0, 1, 0}, half_w, mouth_len, mouth_depth});

  // Tentacles: the third layer, placed on the disk plane by phyllotaxis.
  const bool emergent = text(tent, "mode") == "emergent";
  std::vector<int> cycles;
  // .number, not .integer: the schema's integers include 6.0, whose .integer is 0.
  for (const Value& c : member(tent, "cycles").items) cycles.push_back(static_cast<int>(c.number));
  if (cycles.empty()) cycles = {6, 12, 18, 36};
  int total = 0;
  for (int c : cycles) total += c;
  if (!emergent && (total < 1 || total > 200))
    semantic(member(tent, "cycles"), pointer_append(tp, "cycles"),
             "the tentacle cycles add up to " + std::to_string(total) + ", expected 1 to 200");
  const Value& div = member(tent, "divergence_angle");
  const double divergence = div.type == Value::Type::string ? kGoldenAngleDegrees : div.number;
  const double len_outer = number(tent, "length", 1.1), len_inner = number(tent, "inner_length", 1.4);
  const double r_base = number(tent, "base_radius", 0.1), r_tip = number(tent, "tip_radius", 0.035);
  const double tip_frac = number(tent, "tip_fraction", 0.3), tent_irr = number(tent, "irregularity", 0.12);
  const double spacing = number(tent, "spacing", 1.3);
  const double clear_r = number(tent, "clear_radius", 0.4);
  const double clearance = number(tent, "clearance", 0.06);
  const double blend_width = number(tent, "blend", 1.4);
  const double upright = number(tent, "upright", 0.5);
  const double noise_scale = number(tent, "noise_scale", 0.7);
  const double position_irr = number(tent, "position_irregularity", 0.6);
  const double bend_var = number(tent, "bend_variation", 25);
  const double centre_var = number(tent, "centre_variation", 0.12);
  const double range_var = number(tent, "range_variation", 0.15);
  const double orient_var = number(tent, "orientation_variation", 25);
  if (r_tip > r_base)
    semantic(member(tent, "tip_radius"), pointer_append(tp, "tip_radius"), "a tentacle's tip must not be wider than its base");
  if (clear_r < mouth_len / 2 && !cx.diagnostics.has_errors())
    semantic(member(tent, "clear_radius"), pointer_append(tp, "clear_radius"),
             "the tentacle-free centre (" + format_number(clear_r) + " cm) must hold the mouth, half of whose length is " +
                 format_number(mouth_len / 2) + " cm");
  if (cx.diagnostics.has_errors()) return with_mouth;

  PhyllotaxisSettings ps;
  ps.emergent = emergent;
  ps.cycles = cycles;
  if (emergent) {
    // Rings from the outside in: the fixed mode's four cycle radii, the innermost repeated.
    for (int k = 0; k < 4; ++k) ps.radii.push_back(r_base * (0.85 + 0.25 * k / 3.0));
  } else {
    const int nc = static_cast<int>(cycles.size());
    for (int c = 0; c < nc; ++c) ps.radii.push_back(r_base * (1.1 - 0.25 * (nc > 1 ? double(c) / (nc - 1) : 1.0)));
  }
  ps.divergence_degrees = divergence;
  ps.start_radius = disk_r - (emergent ? ps.radii.front() : ps.radii.back());
  ps.min_radius = std::max(clear_r + r_base, mouth_len / 2 + mouth_w);
  ps.epsilon = 0.02 * r_base;
  ps.spacing = spacing;
  ps.irregularity = position_irr;
  ps.noise_scale = noise_scale;
  ps.seed = mix_seed(seed, 4);
  const PhyllotaxisResult placed = place_phyllotaxis(ps);
  if (!placed.error.empty()) {
    semantic(member(tent, emergent ? "mode" : "cycles"), pointer_append(tp, emergent ? "mode" : "cycles"),
             placed.error + "; use fewer or thinner tentacles, a smaller spacing or a larger disk");
    return with_mouth;
  }
  const int n_cycles = static_cast<int>(placed.counts.size());
  auto cycle_weight = [&](int c) { return n_cycles > 1 ? double(c) / (n_cycles - 1) : 1.0; };  // 1 = outermost

  const FieldFunction body_field = [&tree, with_mouth](vec3 p) { return evaluate(tree, with_mouth, p); };
  // Coherent noise over the crown (section 5.1): one field each for the bend's angle,
  // centre, range and orientation, and one for the length; neighbours vary together.
  const GradientNoise n_angle(mix_seed(seed, 21)), n_centre(mix_seed(seed, 22)), n_range(mix_seed(seed, 23)),
      n_orient(mix_seed(seed, 24)), n_length(mix_seed(seed, 25));
  const double freq = 1.0 / noise_scale;
  struct AxisSample {
    vec3 p;
    double r;
  };
  // A tentacle's shape and its wanted pose (from the noise), then the pose it got.
  struct Tentacle {
    Placement pl;
    vec3 point, normal, n, out_dir, origin;  // n: the axis the tentacle leaves the body along
    double length, r0, rt, sink, total_len, joint, r_joint;
    double angle, azimuth, centre_f, range_f;
    double scale = 1;  // of the wanted angle, lowered when a later neighbour needs room
    bool placed = false;
    Bend bend;
    Affine place;
    std::vector<AxisSample> axis;
  };
  const double margin_bend = number(tent, "margin_bend", 120), inner_bend = number(tent, "inner_bend", 70);
  const double random_bend = number(tent, "random_bend", 30);
  const double deg = kPi / 180.0;
  std::vector<Tentacle> all;
  for (const Placement& pl : placed.placements) {
    Tentacle t;
    t.pl = pl;
    const double w = cycle_weight(pl.cycle);
    const double irr = tent_irr * (0.4 + 0.6 * w);
    // Surface search (section 5.1, steps 1-5): from the disk plane onto the body.
    SurfaceSearchSettings ss;
    ss.step = 0.25 * r_base;
    ss.fallback_direction = {0, 1, 0};
    // Straight down onto the disk where the vertical meets it, which keeps the spacing
    // the phyllotaxis gave in the plane; along the normal (the paper's search) elsewhere.
    std::optional<SurfacePoint> hit;
    {
      double above = height + 1.0, below = height - disk_tube;
      if (evaluate(tree, with_mouth, {pl.x, below, pl.z}).value > kIso && evaluate(tree, with_mouth, {pl.x, above, pl.z}).value < kIso) {
        for (int i = 0; i < 60; ++i) {
          const double mid = 0.5 * (above + below);
          (evaluate(tree, with_mouth, {pl.x, mid, pl.z}).value > kIso ? below : above) = mid;
        }
        const vec3 p{pl.x, 0.5 * (above + below), pl.z};
        const vec3 g = evaluate(tree, with_mouth, p).gradient;
        if (glm::length(g) > 1e-12) hit = frame_at(p, -glm::normalize(g), ss.reference_axis);
      }
    }
    if (!hit) hit = find_surface(body_field, {pl.x, height, pl.z}, ss);
    if (!hit) {
      semantic(member(tent, "cycles"), pointer_append(tp, "cycles"),
               "tentacle " + std::to_string(pl.sequence) + " found no body surface below its place on the disk");
      continue;
    }
    t.point = hit->point;
    t.normal = hit->normal;
    // The paper orients tentacles along the surface normal; the disk's surface is dished
    // (the torus rises above the column's top), so `upright` leans them towards the axis.
    t.n = glm::normalize(glm::mix(t.normal, vec3(0, 1, 0), upright));
    const vec3 q{pl.x * freq, pl.z * freq, 0.5};
    const double na = unit_noise(n_angle, q), nc = unit_noise(n_centre, q + vec3(0, 0, 3.1)),
                 nr = unit_noise(n_range, q + vec3(0, 0, 6.2)), no = unit_noise(n_orient, q + vec3(0, 0, 9.3)),
                 nl = unit_noise(n_length, q + vec3(0, 0, 12.4));
    t.length = (len_inner + (len_outer - len_inner) * w) * (1 + irr * nl);
    t.r0 = pl.radius;
    t.rt = r_tip * (1 + 0.25 * irr * nl);
    t.sink = 0.6 * t.r0;  // the base sits inside the body so the two blend
    t.total_len = t.length + t.sink;
    t.joint = t.sink + t.length * (1 - tip_frac);
    t.r_joint = t.r0 + (t.rt - t.r0) * (t.joint - t.sink) / t.length;
    // Bending direction: outer cycles outward and down, the innermost inward, the rest at random.
    vec3 radial{pl.x, 0, pl.z};
    radial = glm::length(radial) > 1e-9 ? glm::normalize(radial) : vec3(1, 0, 0);
    t.out_dir = radial - glm::dot(radial, t.n) * t.n;
    t.out_dir = glm::length(t.out_dir) > 1e-9 ? glm::normalize(t.out_dir) : vec3(1, 0, 0);
    const int from_outside = n_cycles - 1 - pl.cycle;
    if (from_outside == 0 && n_cycles > 1) {
      // The outer cycle: sharply down over the margin, outward.
      t.angle = margin_bend + bend_var * na;
      t.azimuth = orient_var * no * deg;
      t.centre_f = 0.35, t.range_f = 0.6;
    } else if (pl.cycle == 0 && n_cycles > 1) {
      // The inner cycle: up, then inward over the disk near the tip.
      t.angle = inner_bend + 0.5 * bend_var * na;
      t.azimuth = kPi + 0.5 * orient_var * no * deg;
      t.centre_f = 0.72, t.range_f = 0.4;
    } else if (from_outside == 1 && n_cycles >= 4) {
      // The second cycle from the margin bends down less.
      t.angle = 0.55 * margin_bend + bend_var * na;
      t.azimuth = orient_var * no * deg;
      t.centre_f = 0.4, t.range_f = 0.6;
    } else {
      // The middle cycles: slightly bent, every way.
      t.angle = random_bend + bend_var * na;
      t.azimuth = kPi * no;
      t.centre_f = 0.45, t.range_f = 0.7;
    }
    t.angle = std::clamp(t.angle, 0.0, 178.0);
    t.centre_f = std::clamp(t.centre_f + centre_var * nc, 0.15, 0.85);
    t.range_f = std::clamp(t.range_f + range_var * nr, 0.15, 1.0);
    t.origin = t.point - t.sink * t.n;
    all.push_back(std::move(t));
  }
  if (cx.diagnostics.has_errors()) return with_mouth;

  auto make_bend = [&](const Tentacle& t, double degrees) {
    const double centre = t.total_len * t.centre_f, width = t.total_len * t.range_f;
    double lo = std::max(t.sink, centre - width / 2), hi = std::min(t.total_len, centre + width / 2);
    if (hi - lo < 0.1 * t.total_len) lo = std::max(t.sink, hi - 0.1 * t.total_len);
    Bend b{degrees * deg / (hi - lo), lo, lo, hi};
    // Never fold a tentacle onto itself: keep its radius inside the centre of curvature.
    if (std::abs(b.rate) * t.r0 * 1.2 > 1.0) b.rate = (b.rate > 0 ? 1 : -1) / (1.2 * t.r0);
    return b;
  };
  auto frame_for = [&](const Tentacle& t, double az) {
    const vec3 bend_dir = rotate_about(t.out_dir, t.n, az);
    const vec3 x_axis = glm::normalize(glm::cross(t.n, bend_dir));
    return Affine::from_matrix(frame_matrix(t.origin, x_axis, t.n, bend_dir));
  };
  auto sample_axis = [&](const Tentacle& t, const Affine& place, const Bend& b) {
    std::vector<AxisSample> out;
    const int k = 12;
    for (int i = 0; i <= k; ++i) {
      const double y = t.sink + (t.total_len - t.sink) * i / k;
      const double rad = y <= t.joint ? t.r0 + (t.r_joint - t.r0) * (y - t.sink) / (t.joint - t.sink)
                                      : t.r_joint + (t.rt - t.r_joint) * (y - t.joint) / (t.total_len - t.joint);
      out.push_back({to_world(place, to_world(b, vec3{0, y, 0})), rad});
    }
    return out;
  };
  auto touch = [&](const std::vector<AxisSample>& a, const std::vector<AxisSample>& b) {
    // Over their first halves, which rise from bases the phyllotaxis spaced, the gap
    // grows from nothing to the clearance.
    // The bases themselves, on the body's surface, the phyllotaxis has placed.
    for (std::size_t i = 1; i < a.size(); ++i)
      for (std::size_t j = 1; j < b.size(); ++j)
        if (glm::length(a[i].p - b[j].p) < a[i].r + b[j].r + clearance * std::min(1.0, double(std::min(i, j)) / 6.0)) {
              return true;
        }
    return false;
  };
  // Why a pose is not clear of the centre, the body and the tentacles placed, or empty.
  auto obstacle = [&](std::size_t self, const std::vector<AxisSample>& mine) -> std::string {
    const vec3 tip = mine.back().p;
    if (std::hypot(tip.x, tip.z) < clear_r) return "its tip would enter the tentacle-free centre";
    // The free part of a tentacle never touches the body (it would close a handle). A short
    // one's may still lie in the field of the body it leaves: there it touches only by
    // coming nearer the body than the straight tentacle, or nearer than its last sample.
    const std::vector<AxisSample> straight = sample_axis(all[self], all[self].place, make_bend(all[self], 0));
    for (std::size_t i = mine.size() / 2; i < mine.size(); ++i)
      if (const double f = body_field(mine[i].p).value;
          f > 0.12 && (f > body_field(straight[i].p).value || f >= body_field(mine[i - 1].p).value))
        return "it would touch the body";
    for (std::size_t k = 0; k < all.size(); ++k)
      if (k != self && all[k].placed && touch(mine, all[k].axis)) return "it would touch another tentacle";
    return {};
  };
  // The noise's pose first; then less bend, then other directions, until it is clear.
  auto pose = [&](std::size_t self) -> std::string {
    Tentacle& t = all[self];
    std::string why = "?";
    // Last, upright: upright tentacles on spaced bases never meet.
    for (int turn = 0; turn < 14 && !why.empty(); ++turn) {
      if (turn == 13) {
        t.n = vec3(0, 1, 0);
        t.origin = t.point - t.sink * t.n;
        t.out_dir = glm::length(vec3(t.point.x, 0, t.point.z)) > 1e-9 ? glm::normalize(vec3(t.point.x, 0, t.point.z)) : vec3(1, 0, 0);
      }
      const double az = t.azimuth + (turn % 2 ? 1 : -1) * ((turn + 1) / 2) * 30.0 * deg;
      t.place = frame_for(t, az);
      for (int attempt = 0; attempt < 20 && !why.empty(); ++attempt) {
        t.bend = make_bend(t, t.scale * t.angle * std::pow(0.87, attempt));
        t.axis = sample_axis(t, t.place, t.bend);
        why = obstacle(self, t.axis);
      }
    }
    t.placed = why.empty();
    return why;
  };
  // In order of addition; one still blocked makes the neighbours in the way of its
  // straight pose bend less, and tries again.
  auto place_with_room = [&](std::size_t k) {
    std::string why = pose(k);
    for (int round = 0; round < 6 && !why.empty(); ++round) {
      const Tentacle& t = all[k];
      const std::vector<AxisSample> straight = sample_axis(t, frame_for(t, t.azimuth), make_bend(t, 0));
      for (std::size_t j = 0; j < all.size(); ++j)
        if (j != k && all[j].placed && touch(straight, all[j].axis)) {
          all[j].placed = false;
          all[j].scale *= 0.6;
        }
      why = pose(k);
      for (std::size_t j = 0; j < all.size(); ++j)
        if (j != k && !all[j].placed && j < k) pose(j);
    }
    return why;
  };
  for (std::size_t k = 0; k < all.size(); ++k) place_with_room(k);
  for (int pass = 0; pass < 3; ++pass)
    for (std::size_t k = 0; k < all.size(); ++k)
      if (!all[k].placed) place_with_room(k);
  for (Tentacle& t : all)
    if (!t.placed) {
      // Emergent: a primordium with no room to grow is not added.
      if (emergent) continue;
      const std::string why = pose(static_cast<std::size_t>(&t - all.data()));
      if (why.empty()) continue;
      semantic(member(tent, "cycles"), pointer_append(tp, "cycles"),
               "tentacle " + std::to_string(t.pl.sequence) + " (cycle " + std::to_string(t.pl.cycle + 1) +
                   ") cannot be placed: " + why + "; use a larger spacing or clear_radius, or a smaller clearance");
    }
  if (cx.diagnostics.has_errors()) return with_mouth;

  if (emergent) std::erase_if(all, [](const Tentacle& t) { return !t.placed; });
  std::vector<NodeId> crown;
  for (const Tentacle& t : all) {
    const std::string tptr = pointer_append(tp, "tentacle") + "/" + std::to_string(t.pl.sequence);
    const double support = blend_width * t.r0;
    // The two layers of a tentacle: main branch, then tip (both tapered lines).
    Node main_cone;
    main_cone.data = Cone{{0, 0, 0}, {0, t.joint, 0}, t.r0, t.r_joint, Kernel::wyvill, support};
    Bands bands;
    bands.base = pal.tentacle;
    const double tj = t.sink / t.joint;
    bands.bands.push_back({tj + 0.06, 0.07, pal.spot});
    bands.bands.push_back({tj + (1 - tj) * 0.42, 0.045, pal.ring});
    bands.bands.push_back({tj + (1 - tj) * 0.72, 0.045, pal.ring});
    main_cone.pattern = bands;
    main_cone.origin = tptr + "/main";
    Node tip_cone;
    tip_cone.data = Cone{{0, t.joint, 0}, {0, t.total_len, 0}, t.r_joint, t.rt, Kernel::wyvill, support};
    tip_cone.colour = pal.tentacle;
    tip_cone.origin = tptr + "/tip";
    const NodeId main_id = tree.add(std::move(main_cone));
    const NodeId tip_id = tree.add(std::move(tip_cone));
    tree.finalise(main_id);
    tree.finalise(tip_id);
    cx.primitives += 2;
    NodeId id = add_node(tree, Union{}, {main_id, tip_id}, tptr);
    id = add_node(tree, t.bend, {id}, tptr + "/bend");
    id = add_node(tree, t.place, {id}, tptr + "/place");
    tree.node(id).material = translucent("tentacle", 0.7, 2 * t.r0, pal.tentacle);
    crown.push_back(id);
    Feature base{cx.item_name, "tentacle_base", t.pl.cycle, t.point, t.normal, t.r0, t.length};
    base.angle_degrees = t.bend.angle() / deg;
    cx.features.push_back(base);
    // One base radius above the disk surface, on the axis: where neighbours must be apart.
    cx.features.push_back({cx.item_name, "tentacle_collar", t.pl.cycle,
                           to_world(t.place, to_world(t.bend, vec3{0, t.sink + t.r0, 0})), t.n, t.r0, t.length});
    const vec3 tip_local = to_world(t.bend, vec3{0, t.total_len, 0});
    const vec3 tip_dir = glm::normalize(tip_local - to_world(t.bend, vec3{0, t.total_len - 1e-3, 0}));
    cx.features.push_back({cx.item_name, "tentacle_tip", t.pl.cycle, to_world(t.place, tip_local),
                           glm::normalize(mat3(t.place.forward) * tip_dir), t.rt, t.length});
  }
  // Tentacles join the body, not each other: sum(body, union(tentacles)) is
  // max_i(body + tentacle_i), controlled blending with each tentacle a neighbour of the
  // body alone, and the union keeps the flat evaluator's grid over the crown.
  NodeId creature = with_mouth;
  if (!crown.empty()) {
    const NodeId ring = add_node(tree, Union{}, crown, tp);
    creature = add_node(tree, Sum{}, {with_mouth, ring}, ptr);
  }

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
    const auto turned = [&](vec3 p) { return to_world(aside, to_world(turn, to_world(back, p))); };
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
    move_features([&](vec3 p) { return to_world(whole, p); });
  }
  return creature;
}

}  // namespace reef::compiler
