#include "dermasterias.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "lower/surface_scatter.hpp"
#include "reef/attr/random.hpp"
#include "reef/compiler/lower/builder.hpp"
#include "reef/eval/evaluate.hpp"
#include "spec.hpp"

namespace reef::compiler {

namespace {

using dermasterias::BumpLayout;
using dermasterias::Spec;

constexpr double kDeg = kPi / 180.0;

// One arm's chain of warps, kept so bump starts can be carried through it, and its tip.
struct ArmFrame {
  Affine flatten, side_in, side_out, place;
  Bend tip, side;
  double length = 0, base_radius = 0, tip_radius = 0, lift_start = 0, tip_lift = 0, bend = 0, angle = 0;
  NodeFeature tip_feature;  // in the star's space, on the arm's node
  vec3 to_world(vec3 p) const {
    p = reef::to_world(flatten, p);
    p = reef::to_world(tip, p);
    p = reef::to_world(side_out, reef::to_world(side, reef::to_world(side_in, p)));
    return reef::to_world(place, p);
  }
};

// The star-wide values drawn once, in a fixed order, from the shape generator.
struct Shape {
  double flatten, webbing, disk_r, disk_h, bump_r, density, inset_max;
};

class Star {
 public:
  Star(LowerContext& cx, const Spec& s, const std::string& ptr)
      : cx_(cx),
        tree_(cx.tree),
        s_(s),
        ptr_(ptr),
        arms_ptr_(origin(s, s.arms).pointer),
        bumps_ptr_(origin(s, s.bumps).pointer),
        disk_ptr_(origin(s, s.disk).pointer),
        seed_(mix_seed(cx.seed, s.seed + 0xde57)),
        shape_(draw_shape()),
        skin_pattern_(skin_pattern()) {}

  NodeId build();

 private:
  Shape draw_shape() const;
  Mottle skin_pattern() const;
  NodeId make_disk(double support, double height, const std::string& origin);
  ArmFrame draw_arm(int i);
  NodeId make_arm(const ArmFrame& f, double support, const std::string& armp, bool with_tip);
  NodeId smooth_body();
  vec3 top_start(double x, double z) const;
  void place_madreporite();
  bool place_bump(vec3 start, int group, std::vector<NodeId>& out, const std::string& origin, double spacing);
  void grid_bumps();
  void centre_bumps();
  NodeId join_bumps(NodeId smooth);
  NodeId flat_oral_side(NodeId star);

  LowerContext& cx_;
  Tree& tree_;
  const Spec& s_;
  const std::string ptr_, arms_ptr_, bumps_ptr_, disk_ptr_;  // the nodes' origins: the star's, its groups'
  const std::uint64_t seed_;
  const Shape shape_;
  const Mottle skin_pattern_;
  const double iso_ = kernel_iso_fraction(Kernel::wyvill);
  // The arms: cones rotated into the X-Z plane, on a circle of radius r inside the disk,
  // their axes on the substrate.
  const double circle_r_ = 0.3 * shape_.disk_r;
  const double arm_height_ = 2.0 * shape_.flatten;  // vertical scale of a round cone: half of it stands above the substrate

  std::vector<ArmFrame> frames_;
  std::vector<NodeId> body_children_;  // the disk, then the arms
  ControlledBlend graph_;              // the body's web: each arm with the disk and its next neighbour
  // The smooth body's surface, and the bumps and the madreporite already on it.
  std::optional<SurfaceScatter> surface_;
  Pcg32 bump_rng_{seed_, 33};
  std::vector<NodeId> madreporite_ids_, centre_bumps_;
  std::vector<std::vector<NodeId>> groups_;  // each arm's bumps
};

Shape Star::draw_shape() const {
  Pcg32 rng(seed_, 21);
  Shape sh{};
  sh.flatten = s_.arms.flatten.draw(rng);
  sh.webbing = s_.arms.webbing.draw(rng);
  sh.disk_r = s_.disk.radius.draw(rng);
  sh.disk_h = s_.disk.height.draw(rng);
  sh.bump_r = s_.bumps.radius.draw(rng);
  sh.density = s_.bumps.density.draw(rng);
  sh.inset_max = s_.bumps.inset.draw(rng);
  return sh;
}

Mottle Star::skin_pattern() const {
  Mottle m = mottle(s_.colours.skin, s_.colours.blotch, 0.42, 0.12, mix_seed(seed_, 3));
  m.outline = s_.colours.outline;
  m.outline_width = 0.07;
  return m;
}

// The high central disk: a sphere centred on the substrate, squashed to the disk's
// height; the substrate cuts its lower half away below.
NodeId Star::make_disk(double support, double height, const std::string& origin) {
  const double r = shape_.disk_r;
  const NodeId ball = add_primitive(tree_, Cone{{0, 0, 0}, {0, 0, 0}, r, r, Kernel::wyvill, support}, origin, skin_pattern_);
  cx_.primitives += 1;
  return add_node(tree_, Affine::compose({0, 0, 0}, {0, 0, 0}, {1, height / r, 1}), {ball}, origin + "/shape");
}

// Each arm draws its own length, widths, lift and bend, and records its tip.
ArmFrame Star::draw_arm(int i) {
  const Spec::Arms& a = s_.arms;
  const int count = a.count;
  Pcg32 rng(seed_, 100 + static_cast<std::uint64_t>(i));
  ArmFrame f;
  const double length = a.length.draw(rng);
  f.base_radius = a.base_radius.draw(rng);
  f.tip_radius = a.tip_radius.draw(rng);
  f.tip_lift = a.tip_lift.draw(rng);
  f.bend = a.bend.draw(rng);
  f.angle = a.angles.empty() ? 360.0 * i / count : a.angles[static_cast<std::size_t>(i)];
  f.length = (a.lengths.empty() ? length : a.lengths[static_cast<std::size_t>(i)]) - circle_r_;
  // The cross-section is a dome: a flattened round cone whose lower half the substrate cuts.
  f.flatten = Affine::compose({0, 0, 0}, {0, 0, 0}, {1, 1, arm_height_});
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
  f.place = Affine::from_matrix(frame_matrix(circle_r_ * dir, glm::cross(dir, up), dir, up));
  f.tip_feature = {"arm", i, f.to_world({0, f.length, 0}), dir, f.tip_radius};
  f.tip_feature.length = f.length + circle_r_;
  f.tip_feature.angle_degrees = f.angle;
  return f;
}

// `with_tip`: the arm of the body, not its thin skin, carries the tip.
NodeId Star::make_arm(const ArmFrame& f, double support, const std::string& armp, bool with_tip) {
  NodeId arm = add_primitive(tree_, Cone{{0, 0, 0}, {0, f.length, 0}, f.base_radius, f.tip_radius, Kernel::wyvill, support},
                             armp, skin_pattern_);
  cx_.primitives += 1;
  arm = add_node(tree_, f.flatten, {arm}, armp + "/flatten");
  arm = add_node(tree_, f.tip, {arm}, armp + "/tip_lift");
  if (f.bend != 0) {
    arm = add_node(tree_, f.side_in, {arm}, armp + "/bend_in");
    arm = add_node(tree_, f.side, {arm}, armp + "/bend");
    arm = add_node(tree_, f.side_out, {arm}, armp + "/bend_out");
  }
  arm = add_node(tree_, f.place, {arm}, armp + "/place");
  if (with_tip) tree_.node(arm).features.push_back(f.tip_feature);
  return arm;
}

// The smooth body with its broad fields (wide supports), which give the body its shape:
// the high disk, the arms and the webbing, each arm blending with the disk and its two
// neighbours.
NodeId Star::smooth_body() {
  const int count = s_.arms.count;
  body_children_.push_back(make_disk(shape_.disk_r / iso_, shape_.disk_h, disk_ptr_));
  for (int i = 0; i < count; ++i) frames_.push_back(draw_arm(i));
  for (int i = 0; i < count; ++i) {
    const ArmFrame& f = frames_[static_cast<std::size_t>(i)];
    body_children_.push_back(
        make_arm(f, f.base_radius / iso_ * (1.0 + 0.6 * shape_.webbing), pointer_append(arms_ptr_, "arm") + "/" + std::to_string(i), true));
  }
  for (int i = 0; i < count; ++i) {
    graph_.edges.emplace_back(0u, static_cast<std::uint32_t>(1 + i));
    graph_.edges.emplace_back(static_cast<std::uint32_t>(1 + i), static_cast<std::uint32_t>(1 + (i + 1) % count));
  }
  ControlledBlend body_graph = graph_;
  body_graph.prepare(body_children_.size());
  const NodeId smooth = add_node(tree_, body_graph, body_children_, ptr_ + "/body");
  SurfaceSearchSettings ss;
  ss.step = 0.2 * std::min(s_.arms.tip_radius.lo, shape_.bump_r);
  ss.fallback_direction = {0, 1, 0};
  // Cells as wide as two of the largest bumps crowd each other at the grid's spacing.
  surface_.emplace([this, smooth](vec3 p) { return evaluate(tree_, smooth, p); }, ss, 0.85 * 2.4 * shape_.bump_r);
  return smooth;
}

// The body's upper surface above (x, z) lies above this point: a march up from the substrate.
vec3 Star::top_start(double x, double z) const {
  double y = 0.0;
  while (y < 50.0 && surface_->field()({x, y, z}).value >= kIso) y += 0.05;
  return vec3{x, y, z};
}

// The madreporite: a small light button on the disk's upper side, off centre between the
// first two arms.
void Star::place_madreporite() {
  const double button_radius = s_.disk.madreporite.radius;
  if (button_radius <= 0) return;
  const int count = s_.arms.count;
  const double a = (frames_[0].angle + 0.5 * (s_.arms.angles.empty() ? 360.0 / count : frames_[1].angle - frames_[0].angle)) * kDeg;
  const double rho = s_.disk.madreporite.offset * shape_.disk_r;
  const auto hit = surface_->land(top_start(rho * std::cos(a), rho * std::sin(a)));
  if (!hit) return;
  const vec3 centre = pushed_in(*hit, 0.3 * button_radius);
  madreporite_ids_.push_back(add_primitive(tree_, Point{centre, {Kernel::wyvill, button_radius}}, origin(s_, s_.disk.madreporite).pointer, std::nullopt,
                                   s_.colours.madreporite));
  ++cx_.primitives;
  surface_->keep(hit->point, button_radius);  // bumps keep clear of it
  NodeFeature f{"madreporite", -1, centre, hit->normal, button_radius};
  f.depth = 0.3 * button_radius;
  tree_.node(madreporite_ids_.back()).features.push_back(f);
}

// A point primitive moved onto the surface, then pushed in by a seeded offset, by the
// method the scatter pattern shares (surface_scatter.hpp). Two bumps closer than
// `spacing` times their radii run into one lump whose top shows neither colour: a bump
// too close to one already placed is made smaller, or left out when it would be under
// 0.7 of the bump radius.
bool Star::place_bump(vec3 start, int group, std::vector<NodeId>& out, const std::string& origin, double spacing) {
  const auto hit = surface_->land(start);
  if (!hit) return false;
  const double bump_r = shape_.bump_r;
  const double depth = bump_rng_.uniform(0.0, shape_.inset_max) * bump_r;
  const double radius = surface_->room(hit->point, bump_r * bump_rng_.uniform(0.8, 1.2), spacing);
  const std::vector<Colour>& palette = s_.colours.palette;
  const Colour c = palette[bump_rng_.below(static_cast<std::uint32_t>(palette.size()))];
  const vec3 centre = pushed_in(*hit, depth);
  if (radius < 0.7 * bump_r) return false;
  surface_->keep(hit->point, radius);
  out.push_back(add_primitive(tree_, Point{centre, {Kernel::wyvill, radius}}, origin, std::nullopt, c));
  ++cx_.primitives;
  NodeFeature f{"bump", group, centre, hit->normal, radius};
  f.depth = depth;
  tree_.node(out.back()).features.push_back(f);
  return true;
}

// Figure 12: a staggered grid over the upper side of every arm, in the arm's own frame
// (rows along its axis, bumps across the arc of its cross-section), at the density asked.
void Star::grid_bumps() {
  const double spacing = 1.0 / std::sqrt(shape_.density);
  const double phi_max = 75.0 * kDeg;  // the upper side of the arm: the oral side lies on the substrate
  for (int i = 0; i < s_.arms.count; ++i) {
    const ArmFrame& f = frames_[static_cast<std::size_t>(i)];
    std::vector<NodeId>& group = groups_[static_cast<std::size_t>(i)];
    const double y0 = std::max(0.0, 0.45 * shape_.disk_r - circle_r_);
    double area = 0.0;
    int row = 0;
    for (double y = y0 + 0.5 * spacing; y < f.length - 0.25 * spacing; y += spacing, ++row) {
      const double r = f.base_radius + (f.tip_radius - f.base_radius) * y / f.length;
      // Arc across the top of the flattened cross-section (an ellipse's arc, by segments).
      double arc = 0.0;
      const int steps = 32;
      for (int k = 0; k < steps; ++k) {
        const double a0 = -phi_max + 2 * phi_max * k / steps, a1 = -phi_max + 2 * phi_max * (k + 1) / steps;
        arc += std::hypot(r * (std::sin(a1) - std::sin(a0)), r * arm_height_ * (std::cos(a1) - std::cos(a0)));
      }
      area += arc * spacing;
      const int across = std::max(1, static_cast<int>(std::lround(arc / spacing)));
      const double shift = (row % 2) * 0.5;  // alternate rows offset: a staggered grid
      for (int k = 0; k < across; ++k) {
        const double u = (k + 0.5 + shift) / (across + (row % 2 ? 0.5 : 0.0));
        const double phi = -phi_max + 2 * phi_max * std::clamp(u, 0.0, 1.0);
        const vec3 local{r * std::sin(phi), y, r * std::cos(phi)};
        place_bump(f.to_world(local), i, group,
                   pointer_append(bumps_ptr_, "grid") + "/" + std::to_string(i) + "/" + std::to_string(group.size()), 0.85);
      }
    }
    if (!group.empty()) tree_.node(group.front()).features.front().area = area;
  }
}

// Figure 13: a few bumps at random angles and radii near the centre, drawn again (up to
// 50 times) where a bump would land on another.
void Star::centre_bumps() {
  const double disk_r = shape_.disk_r;
  for (int k = 0; k < s_.bumps.count; ++k)
    for (int attempt = 0; attempt < 50; ++attempt) {
      const double a = bump_rng_.uniform(0.0, 2 * kPi), rho = disk_r * 0.85 * std::sqrt(bump_rng_.uniform());
      if (place_bump(top_start(rho * std::cos(a), rho * std::sin(a)), -1, centre_bumps_,
                     pointer_append(bumps_ptr_, "centre") + "/" + std::to_string(centre_bumps_.size()), 1.2))
        break;
    }
}

// The broad body's groups (the disk with an arm and its neighbour: the web), and each
// bump group with a thin skin of its own arm and of the disk: the same surfaces with a
// short support, so that a bump's field is most of the field at its top (its colour
// shows) and its skirt hardly lifts the skin around it. Bumps never blend with another arm.
NodeId Star::join_bumps(NodeId smooth) {
  const bool any = !centre_bumps_.empty() || !madreporite_ids_.empty() ||
                   std::any_of(groups_.begin(), groups_.end(), [](const auto& g) { return !g.empty(); });
  if (!any) return smooth;
  const double skin_depth = 0.7 * shape_.bump_r;  // how far the thin skin's field reaches out, cm
  std::vector<NodeId> children = body_children_;
  ControlledBlend graph = graph_;
  const auto skin_disk = static_cast<std::uint32_t>(children.size());
  // The disk's skin is as high as the body's top, which the arms' fields raise above the disk's own.
  const double skin_h = top_start(0, 0).y;
  children.push_back(make_disk(skin_depth / (1.0 - iso_) * shape_.disk_r / skin_h, skin_h, disk_ptr_ + "/skin"));
  for (int i = 0; i < s_.arms.count; ++i) {
    const auto& group = groups_[static_cast<std::size_t>(i)];
    if (group.empty()) continue;
    const std::string armp = pointer_append(arms_ptr_, "arm") + "/" + std::to_string(i);
    const auto skin_arm = static_cast<std::uint32_t>(children.size());
    children.push_back(make_arm(frames_[static_cast<std::size_t>(i)], skin_depth / (1.0 - iso_) / arm_height_, armp + "/skin", false));
    const auto g = static_cast<std::uint32_t>(children.size());
    children.push_back(add_node(tree_, Sum{}, group, pointer_append(bumps_ptr_, "grid") + "/" + std::to_string(i)));
    graph.edges.emplace_back(skin_arm, skin_disk);
    graph.edges.emplace_back(g, skin_arm);
    graph.edges.emplace_back(g, skin_disk);
  }
  if (!centre_bumps_.empty()) {
    const auto g = static_cast<std::uint32_t>(children.size());
    children.push_back(add_node(tree_, Sum{}, centre_bumps_, pointer_append(bumps_ptr_, "centre")));
    graph.edges.emplace_back(g, skin_disk);
  }
  if (!madreporite_ids_.empty()) {
    const auto g = static_cast<std::uint32_t>(children.size());
    children.push_back(madreporite_ids_[0]);
    graph.edges.emplace_back(g, skin_disk);
  }
  graph.prepare(children.size());
  return add_node(tree_, graph, children, ptr_ + "/blend");
}

// The oral side lies flat on the substrate (y = 0): a smooth intersection (Ricci with a
// negative exponent) of the star with the half-space above y = 0, which is the inside of
// a sphere of radius 1 km resting on the substrate (under 1e-3 mm from the plane across
// the star). Its field is the offset form of a cone primitive with a short support, so
// it is steep at the substrate and the rim rounds over a few millimetres instead of
// creasing; and the mesher's sizing, which reads each primitive's radius, asks for no
// finer triangles because of it.
NodeId Star::flat_oral_side(NodeId star) {
  const double ground_r = 1e5, ground_support = 1.0;
  const NodeId above = add_primitive(tree_, Cone{{0, ground_r, 0}, {0, ground_r, 0}, ground_r, ground_r, Kernel::wyvill, ground_support},
                                     ptr_ + "/substrate", std::nullopt, s_.colours.oral);
  cx_.primitives += 1;
  return add_node(tree_, RicciBlend{-8.0}, {star, above}, ptr_);
}

NodeId Star::build() {
  const NodeId smooth = smooth_body();
  place_madreporite();
  groups_.resize(static_cast<std::size_t>(s_.arms.count));
  if (s_.bumps.layout == BumpLayout::grid) grid_bumps();
  else if (s_.bumps.layout == BumpLayout::centre) centre_bumps();
  return flat_oral_side(join_bumps(smooth));
}

}  // namespace

NodeId lower_dermasterias(LowerContext& cx, const Value& spec, const std::string& ptr) {
  const Spec s = dermasterias::read_spec(spec, ptr);
  if (!dermasterias::check_spec(cx, s) || cx.diagnostics.has_errors()) return add_node(cx.tree, Sum{}, {}, ptr);
  return Star(cx, s, ptr).build();
}

}  // namespace reef::compiler
