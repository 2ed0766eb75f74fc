// The bed (kind: bed): its expansion into one scene item per instance, the placement on
// the substrate's surface (no two instances meet, each rests on the surface), its
// determinism and per-species streams, and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/lower/bed.hpp"
#include "reef/eval/evaluate.hpp"
#include "reef/search/surface_search.hpp"
#include "support/helpers.hpp"

namespace reef::compiler {
namespace {

using nlohmann::json;

// A small bed on a flattened ball 20 cm across: capsules whose base sits 1 above their
// origin (so a placement that ignored the base would float), and blobs of drawn radius.
std::string small_bed(int knobs, int blobs, int seed = 0, const std::string& extra = "") {
  return "version: 1\nunits: cm\nseed: 3\nscene:\n"
         "  - {kind: point, name: rock, radius: 10, transform: {scale: [1, 0.6, 1]}}\n"
         "  - kind: bed\n    onto: rock\n    seed: " + std::to_string(seed) + "\n    species:\n"
         "      - name: knob\n"
         "        template: {kind: segment, a: [0, 1.3, 0], b: [0, 2.4, 0], radius: 0.3}\n"
         "        count: " + std::to_string(knobs) + "\n"
         "        scale: [0.8, 1.2]\n        clearance: 0.1\n"
         "      - name: blob\n"
         "        template: {kind: point, radius: 0.6, centre: [0, 0.6, 0]}\n"
         "        count: " + std::to_string(blobs) + "\n"
         "        scale: [0.7, 1.3]\n        orient: upright\n        max_slope: 40\n"
         "        vary: [{field: /radius, min: 0.5, max: 0.7}]\n" + extra;
}

CompiledSpec lowered(const std::string& text) {
  LoadedSpec l = load_spec_text(text, "bed.yaml");
  std::string why;
  for (const Diagnostic& d : l.diagnostics.list()) why += d.pointer + ": " + d.message + "\n";
  if (!l.spec) ADD_FAILURE() << why;
  return l.spec ? *l.spec : CompiledSpec{};
}

std::vector<Diagnostic> errors_of(const std::string& text) {
  LoadedSpec l = load_spec_text(text, "bed.yaml");
  EXPECT_FALSE(l.spec);
  std::vector<Diagnostic> out;
  for (const Diagnostic& d : l.diagnostics.list())
    if (d.severity == Severity::error) out.push_back(d);
  return out;
}

const SceneItem* item_named(const CompiledSpec& s, const std::string& name) {
  for (const SceneItem& i : s.items)
    if (i.name == name) return &i;
  return nullptr;
}

const mat4& placement(const CompiledSpec& s, const SceneItem& item) {
  return std::get<Affine>(s.tree.node(item.root).data).forward;
}

TEST(Bed, ExpandsIntoOneNamedItemPerInstance) {
  const CompiledSpec s = lowered(small_bed(20, 15));
  ASSERT_EQ(s.items.size(), 36u);
  EXPECT_EQ(s.items[0].name, "rock");
  std::map<std::string, int> kinds;
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(item_named(s, "bed/knob/" + std::to_string(k))) << k;
  for (int k = 0; k < 15; ++k) ASSERT_TRUE(item_named(s, "bed/blob/" + std::to_string(k))) << k;
  for (const SceneItem& i : s.items) ++kinds[i.kind];
  EXPECT_EQ(kinds["segment"], 20);
  EXPECT_EQ(kinds["point"], 16);
  // The dump names every node of an instance by the instance.
  const json dump = json::parse(dump_tree(s));
  EXPECT_EQ(dump["items"][1]["root"]["id"], "bed/knob/0");
  EXPECT_EQ(dump["items"][1]["root"]["children"][0]["id"], "bed/knob/0/template");
}

// The marching-tetrahedra area of a ball of radius 20 is its 4 pi r^2 within 1%, and the
// part within 90 degrees of level is half of it.
TEST(Bed, SurfaceAreaOfABallIsItsArea) {
  const CompiledSpec s = lowered("version: 1\nscene:\n  - {kind: point, name: ball, radius: 20}\n");
  const auto tris = surface_triangles(s.tree, s.items[0].root, 48);
  const double area = 4 * kPi * 400;
  EXPECT_NEAR(surface_area(tris, 180), area, 0.01 * area);
  EXPECT_NEAR(surface_area(tris, 90), area / 2, 0.01 * area);
}

// A density is a count over the area: 100 per m2 on a ball of 0.2 m radius (0.503 m2) is 50.
TEST(Bed, DensityIsACountOverTheSurfacesArea) {
  const CompiledSpec s = lowered(
      "version: 1\nunits: cm\nscene:\n  - {kind: point, name: ball, radius: 20}\n"
      "  - {kind: bed, onto: ball, species: [{name: p, template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}, "
      "density: 100}]}\n");
  EXPECT_NEAR(static_cast<double>(s.items.size() - 1), 50.0, 1.0);
}

// Point in a closed mesh: the parity of a ray's crossings.
bool inside(const Mesh& m, vec3 p) {
  const vec3 d = glm::normalize(vec3(1, 0.1234, 0.0571));
  int crossings = 0;
  for (const auto& t : m.triangles) {
    const vec3 a = m.positions[t[0]], e1 = m.positions[t[1]] - a, e2 = m.positions[t[2]] - a;
    const vec3 q = glm::cross(d, e2);
    const double det = glm::dot(e1, q);
    if (std::abs(det) < 1e-14) continue;
    const vec3 s = p - a;
    const double u = glm::dot(s, q) / det;
    if (u < 0 || u > 1) continue;
    const vec3 r = glm::cross(s, e1);
    const double v = glm::dot(d, r) / det;
    if (v < 0 || u + v > 1) continue;
    if (glm::dot(e2, r) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

bool boxes_meet(const Box& a, const Box& b) { return !a.intersected(b).empty(); }

class MeshedBed : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    spec_ = new CompiledSpec(lowered(small_bed(120, 25)));
    CompileOptions o;
    o.quality = QualityPreset::draft;
    meshes_ = new std::vector<ItemMesh>(mesh_spec(*spec_, o));
    // Alike instances share one mesh, meshed in its own frame: each is checked where it is.
    world_ = new std::vector<Mesh>;
    for (std::size_t k = 0; k < meshes_->size(); ++k) world_->push_back(item_world_mesh(*meshes_, k));
  }
  static void TearDownTestSuite() {
    delete world_;
    delete meshes_;
    delete spec_;
  }
  static CompiledSpec* spec_;
  static std::vector<ItemMesh>* meshes_;
  static std::vector<Mesh>* world_;
};
CompiledSpec* MeshedBed::spec_ = nullptr;
std::vector<ItemMesh>* MeshedBed::meshes_ = nullptr;
std::vector<Mesh>* MeshedBed::world_ = nullptr;

// No vertex of an instance's mesh lies inside another's, checked on every pair whose
// meshes' boxes meet (8 pairs in this crowded bed of 145; darts kept without the room
// check put a capsule's vertex inside a blob, checked by hand on 2026-12-21).
TEST_F(MeshedBed, NoInstanceIsInsideAnother) {
  const std::vector<ItemMesh>& m = *meshes_;
  ASSERT_EQ(m.size(), 146u);
  std::size_t pairs = 0;
  for (std::size_t i = 1; i < m.size(); ++i) {
    ASSERT_TRUE(m[i].result.status.ok()) << m[i].name << ": " << m[i].result.status.message;
    for (std::size_t j = 1; j < m.size(); ++j) {
      const std::vector<Mesh>& w = *world_;
      if (i == j || !boxes_meet(w[i].bounds(), w[j].bounds())) continue;
      ++pairs;
      for (const vec3& p : w[i].positions)
        ASSERT_FALSE(inside(w[j], p)) << m[i].name << " has a vertex inside " << m[j].name;
    }
  }
  EXPECT_GT(pairs, 0u) << "no two meshes' boxes meet: the bed checks nothing";
  RecordProperty("pairs_checked", static_cast<int>(pairs));
  std::printf("%zu pairs of instances whose meshes' boxes meet, none inside another\n", pairs);
}

// Each instance's lowest point along its own up axis lies on the substrate's surface. It is
// a mesh vertex, so within a draft facet of the true point: within 0.02 cm of the rock for
// the normal-turned capsules (0.013 measured), within 0.1 cm for the upright blobs on
// slopes up to 40 degrees (0.061), whose lowest vertex beside the point of contact lies a
// facet's width times the slope's tangent above or below the rock. A placement that
// ignored the capsules' bases (1 cm above their origins) would float them 1 cm.
TEST_F(MeshedBed, EveryInstanceRestsOnTheSubstrate) {
  const CompiledSpec& s = *spec_;
  const NodeId rock = s.items[0].root;
  const FieldFunction field = [&](vec3 p) { return evaluate(s.tree, rock, p); };
  SurfaceSearchSettings ss;
  ss.step = 0.002;
  double highest = 0, deepest = 0, worst_normal = 0;
  for (std::size_t i = 1; i < meshes_->size(); ++i) {
    const Mesh& mesh = (*world_)[i];
    const vec3 up = glm::normalize(vec3(placement(s, s.items[i])[1]));
    vec3 low = mesh.positions.front();
    for (const vec3& p : mesh.positions)
      if (glm::dot(p, up) < glm::dot(low, up)) low = p;
    const auto hit = find_surface(field, low, ss);
    ASSERT_TRUE(hit) << s.items[i].name;
    const double gap = glm::length(hit->point - low);
    const bool buried = field(low).value > kIso;
    (buried ? deepest : highest) = std::max(buried ? deepest : highest, gap);
    const bool upright = s.items[i].name.find("/blob/") != std::string::npos;
    if (!upright) worst_normal = std::max(worst_normal, gap);
    EXPECT_LT(gap, upright ? 0.1 : 0.02) << s.items[i].name << "'s lowest point is " << gap << (buried ? " inside" : " above")
                                        << " the rock";
  }
  RecordProperty("highest_cm", std::to_string(highest));
  RecordProperty("deepest_cm", std::to_string(deepest));
  std::printf("lowest points: at most %.4f cm above the rock, %.4f cm into it; %.4f for the normal-turned\n", highest,
              deepest, worst_normal);
}

// The footprint holds the whole mesh: every vertex of each instance lies in the sphere its
// placement kept clear (the footprint of its template, moved by its placement).
TEST_F(MeshedBed, EveryMeshLiesInItsFootprint) {
  const CompiledSpec& s = *spec_;
  double worst = 0;
  for (std::size_t i = 1; i < meshes_->size(); ++i) {
    const mat4& m = placement(s, s.items[i]);
    const Footprint f = footprint(s.tree, s.tree.node(s.items[i].root).children[0]);
    const vec3 centre = vec3(m * glm::dvec4(f.centre, 1.0));
    const double radius = f.radius * glm::length(vec3(m[0]));
    double farthest = 0;
    for (const vec3& p : (*world_)[i].positions) farthest = std::max(farthest, glm::length(p - centre));
    EXPECT_LE(farthest, radius) << s.items[i].name;
    worst = std::max(worst, farthest / radius);
    // And it is not the box's loose sphere (its support's box's corners, twice as far).
    EXPECT_LT(f.radius, 0.6 * 0.5 * s.tree.node(s.tree.node(s.items[i].root).children[0]).bounds.diagonal())
        << s.items[i].name;
  }
  std::printf("the farthest vertex lies at %.4f of its footprint's radius\n", worst);
}

TEST(Bed, TheSameSeedGivesTheSameBed) {
  const std::string a = dump_tree(lowered(small_bed(20, 15)));
  EXPECT_EQ(a, dump_tree(lowered(small_bed(20, 15))));
  EXPECT_NE(a, dump_tree(lowered(small_bed(20, 15, 1))));
}

json item_json(const CompiledSpec& s, const std::string& name) {
  for (std::size_t i = 0; i < s.items.size(); ++i)
    if (s.items[i].name == name) return json::parse(dump_item(s, i));
  ADD_FAILURE() << "no item " << name;
  return {};
}

// Fewer blobs (the species placed last) leave every knob in place; more knobs leave every
// blob its own draws (its shape, from its seed and vary, and its scale): each species has
// its own stream, and a later one moves only where an earlier one now stands.
TEST(Bed, AChangedCountMovesNoOtherSpeciesDraws) {
  const CompiledSpec base = lowered(small_bed(20, 15));
  const CompiledSpec fewer_blobs = lowered(small_bed(20, 9));
  for (int k = 0; k < 20; ++k) {
    const std::string n = "bed/knob/" + std::to_string(k);
    EXPECT_EQ(item_json(base, n), item_json(fewer_blobs, n)) << n;
  }
  for (int k = 0; k < 9; ++k) {
    const std::string n = "bed/blob/" + std::to_string(k);
    EXPECT_EQ(item_json(base, n), item_json(fewer_blobs, n)) << n;
  }
  const CompiledSpec more_knobs = lowered(small_bed(30, 15));
  for (int k = 0; k < 15; ++k) {
    const std::string n = "bed/blob/" + std::to_string(k);
    const json a = item_json(base, n), b = item_json(more_knobs, n);
    EXPECT_EQ(a["root"]["children"][0], b["root"]["children"][0]) << n << "'s shape moved";
    EXPECT_NEAR(glm::length(vec3(placement(base, *item_named(base, n))[0])),
                glm::length(vec3(placement(more_knobs, *item_named(more_knobs, n))[0])), 1e-12)
        << n << "'s scale moved";
  }
  for (int k = 0; k < 20; ++k) {
    const std::string n = "bed/knob/" + std::to_string(k);
    EXPECT_EQ(item_json(base, n), item_json(more_knobs, n)) << n;
  }
  // Each blob throws its own darts, so the ten added knobs move only the blobs whose first
  // free dart they now cover (and those that move into another's room): few of them. A
  // bed of one stream of darts for all would hand every dart after the first added knob's
  // to another instance.
  int moved = 0;
  for (int k = 0; k < 15; ++k) {
    const std::string n = "bed/blob/" + std::to_string(k);
    moved += placement(base, *item_named(base, n)) != placement(more_knobs, *item_named(more_knobs, n));
  }
  EXPECT_LE(moved, 5) << "of 15 blobs";
  std::printf("ten more knobs moved %d of the 15 blobs\n", moved);
}

// How far p lies inside the surface of the node's field (negative: outside), to first order.
double depth_inside(const Tree& t, NodeId root, vec3 p) {
  const FieldSample f = evaluate(t, root, p);
  const double g = glm::length(f.gradient);
  return g > 0 ? (f.value - kIso) / g : (f.value > kIso ? 1.0 : -1.0);
}

// How one instance's mesh meets the rock: its deepest vertex in the rock's field, and the
// area of its triangles that lie on the rock's surface (each vertex within `tolerance`).
struct OnRock {
  double deepest = -1e9, area = 0;
};
OnRock on_rock(const CompiledSpec& s, const Mesh& m, double tolerance) {
  OnRock r;
  std::vector<char> on(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const double d = depth_inside(s.tree, s.items[0].root, m.positions[i]);
    r.deepest = std::max(r.deepest, d);
    on[i] = std::abs(d) <= tolerance;
  }
  for (const auto& t : m.triangles)
    if (on[t[0]] && on[t[1]] && on[t[2]])
      r.area += 0.5 * glm::length(glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
  return r;
}

// Pressed 0.2 into the rock, each capsule's round end (radius 0.24 to 0.36) is cut by the
// rock: it sits on a patch of the rock's surface about 0.18 to 0.33 cm2 (a spherical cap's
// base, the rock nearly flat beneath it), with no vertex inside the rock; resting unpressed,
// the same capsules touch the rock at a point (no patch). The rock's own mesh keeps its shape.
TEST(Bed, APressedInstanceSitsOnAPatchOfTheSubstrateWithNoGapAndNoOverlap) {
  const std::string knobs =
      "version: 1\nunits: cm\nseed: 3\nmesh: {quality: preview}\nscene:\n"
      "  - {kind: point, name: rock, radius: 10, transform: {scale: [1, 0.6, 1]}}\n"
      "  - kind: bed\n    onto: rock\n    species:\n"
      "      - name: knob\n"
      "        template: {kind: segment, a: [0, 1.3, 0], b: [0, 2.4, 0], radius: 0.3}\n"
      "        count: 12\n        scale: [0.8, 1.2]\n        clearance: 0.1\n";
  const CompiledSpec pressed = lowered(knobs + "        press: 0.2\n"), resting = lowered(knobs);
  const auto pm = mesh_spec(pressed, CompileOptions{}), rm = mesh_spec(resting, CompileOptions{});
  ASSERT_EQ(pm.size(), 13u);
  ASSERT_EQ(rm.size(), 13u);
  const double tolerance = 0.005;
  double least = 1e9, deepest = -1e9, resting_most = 0;
  for (std::size_t i = 1; i < pm.size(); ++i) {
    ASSERT_TRUE(pm[i].result.status.ok()) << pm[i].name << ": " << pm[i].result.status.message;
    EXPECT_FALSE(pm[i].mesh_of) << pm[i].name << " shares a mesh: a pressed instance's cut is its own";
    const Mesh& m = pm[i].result.mesh;
    EXPECT_TRUE(test::is_closed_manifold(m)) << pm[i].name;
    const OnRock p = on_rock(pressed, m, tolerance);
    least = std::min(least, p.area);
    deepest = std::max(deepest, p.deepest);
    EXPECT_GT(p.area, 0.12) << pm[i].name << " sits on no patch of the rock";
    EXPECT_LT(p.area, 0.45) << pm[i].name;
    EXPECT_LE(p.deepest, tolerance) << pm[i].name << " has a vertex inside the rock";
    const OnRock r = on_rock(resting, item_world_mesh(rm, i), tolerance);
    resting_most = std::max(resting_most, r.area);
    EXPECT_LT(r.area, 0.01) << rm[i].name;
  }
  EXPECT_EQ(pm[0].result.mesh.positions, rm[0].result.mesh.positions) << "the pressed rock changed its shape";
  std::printf("pressed: patches of at least %.3f cm2, deepest vertex %.4f cm in the rock; resting: at most %.4f cm2\n", least,
              deepest, resting_most);
}

std::string bed_on(const std::string& onto, const std::string& species) {
  return "version: 1\nunits: cm\nscene:\n  - {kind: point, name: rock, radius: 10}\n"
         "  - {kind: intersection, name: nothing, children: [{kind: point, radius: 1}, "
         "{kind: point, radius: 1, centre: [10, 0, 0]}]}\n"
         "  - kind: bed\n    onto: " + onto + "\n    species:\n" + species;
}

const std::string kKnob = "      - {name: knob, template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}, count: 10}\n";

TEST(Bed, AnUnknownSubstrateIsAnErrorAtOnto) {
  const auto e = errors_of(bed_on("rok", kKnob));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].code, DiagnosticCode::unknown_name);
  EXPECT_EQ(e[0].pointer, "/scene/2/onto");
  EXPECT_EQ(e[0].position.line, 7);
  EXPECT_EQ(e[0].hint, "did you mean 'rock'?");
}

TEST(Bed, ASubstrateWithoutASurfaceIsAnError) {
  const auto e = errors_of(bed_on("nothing", kKnob));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].pointer, "/scene/2/onto");
  EXPECT_NE(e[0].message.find("has no surface"), std::string::npos) << e[0].message;
}

TEST(Bed, MoreThanFitSaysHowManyFit) {
  const auto e = errors_of(bed_on("rock", "      - {name: knob, template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}, count: 2000}\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].pointer, "/scene/2/species/0/count");
  EXPECT_EQ(e[0].message.rfind("only ", 0), 0u) << e[0].message;
  const int fit = std::stoi(e[0].message.substr(5));
  EXPECT_GT(fit, 100);
  EXPECT_LT(fit, 2000);
  // And that many do fit.
  const CompiledSpec s = lowered(bed_on("rock", "      - {name: knob, template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}, count: " +
                                                    std::to_string(fit) + "}\n"));
  EXPECT_EQ(s.items.size(), static_cast<std::size_t>(fit) + 2);
}

TEST(Bed, AFootprintLargerThanTheSubstrateIsAnError) {
  const auto e = errors_of(bed_on("rock", "      - {name: boulder, template: {kind: point, radius: 30}, count: 1}\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].pointer, "/scene/2/species/0/template");
  EXPECT_NE(e[0].message.find("larger than the substrate 'rock'"), std::string::npos) << e[0].message;
}

TEST(Bed, ACountPastTheItemLimitIsAnError) {
  const auto e = errors_of(bed_on("rock", "      - {name: knob, template: {kind: point, radius: 0.5}, count: 10001}\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].code, DiagnosticCode::limit);
  EXPECT_EQ(e[0].pointer, "/scene/2/species/0/count");
  EXPECT_NE(e[0].message.find("past the limit of 9998 more scene items"), std::string::npos) << e[0].message;
}

TEST(Bed, ASpeciesNeedsCountOrDensity) {
  const auto e = errors_of(bed_on("rock", "      - {name: knob, template: {kind: point, radius: 0.5}}\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].pointer, "/scene/2/species/0");
  EXPECT_NE(e[0].message.find("count or density"), std::string::npos) << e[0].message;
}

// A track names its item by its place in the scene list, which a bed's instances shift.
TEST(Bed, ATimelineBesideABedIsRefused) {
  const auto e = errors_of(bed_on("rock", kKnob) +
                           "timeline:\n  fps: 2\n  phases: [{name: a, duration: 1}]\n  tracks:\n"
                           "    - pointer: /scene/0/radius\n      keys: [{time: 0, value: 10}, {time: 1, value: 11}]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].pointer, "/timeline");
  EXPECT_NE(e[0].message.find("a timeline does not go with a bed yet"), std::string::npos) << e[0].message;
}

TEST(Bed, ABedInsideANodeIsRefusedByTheSchema) {
  const auto e = errors_of(
      "version: 1\nscene:\n  - kind: union\n    children:\n      - {kind: point, radius: 1}\n"
      "      - {kind: bed, onto: x, species: []}\n");
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(e[0].pointer, "/scene/0/children/1/kind");
}

TEST(Bed, APressOverHalfAnInstancesHeightIsAnError) {
  const auto e = errors_of(bed_on("rock", "      - {name: knob, template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}, "
                                          "count: 3, press: 0.6}\n"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].pointer, "/scene/2/species/0/press");
  EXPECT_EQ(e[0].position.line, 9);
  EXPECT_NE(e[0].message.find("(1 high at its centre, at scale 1) more than half its height into the substrate: expected a "
                              "press of at most 0.5"),
            std::string::npos)
      << e[0].message;
}

// A contact between two instances, or an instance and its substrate, would change nothing:
// the bed keeps instances apart and rests each on a point of the substrate.
TEST(Bed, AContactBetweenInstancesOrWithTheSubstrateIsAnError) {
  const std::string knobs = "      - {name: knob, template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}, count: 3}\n";
  auto e = errors_of(bed_on("rock", knobs) + "contact:\n  - between: [bed/knob/0, bed/knob/1]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].pointer, "/contact/0/between");
  EXPECT_EQ(e[0].position.line, 11);
  EXPECT_NE(e[0].message.find("are instances of the bed 'bed', which places them clear of each other"), std::string::npos)
      << e[0].message;
  e = errors_of(bed_on("rock", knobs) + "contact:\n  - between: [rock, bed/knob/2]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].message.find("'bed/knob/2' rests on its substrate 'rock', touching it at a point"), std::string::npos)
      << e[0].message;
  EXPECT_NE(e[0].message.find("expected `press` on its species"), std::string::npos) << e[0].message;
  const std::string pressed = "      - {name: knob, template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}, count: 3, press: 0.1}\n";
  e = errors_of(bed_on("rock", pressed) + "contact:\n  - between: [rock, bed/knob/2]\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].message.find("'bed/knob/2' is pressed into its substrate 'rock' already"), std::string::npos) << e[0].message;
  // Two beds' instances may meet (each bed keeps only its own apart): a second bed on the rock.
  const std::string two_beds = bed_on("rock", knobs) + "  - {kind: bed, name: other, onto: rock, species: [{name: knob, "
                               "template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}, count: 3}]}\n";
  EXPECT_EQ(lowered(two_beds).items.size(), 8u);
  const LoadedSpec across = load_spec_text(two_beds + "contact:\n  - between: [bed/knob/0, other/knob/0]\n", "bed.yaml");
  for (const Diagnostic& d : across.diagnostics.list())
    EXPECT_EQ(d.message.find("instances of the bed"), std::string::npos) << d.message;
  // An instance and another hand-written item may be in contact.
  const CompiledSpec s = lowered(bed_on("rock", knobs) +
                                 "  - {kind: point, name: pebble, radius: 12}\ncontact:\n  - between: [pebble, bed/knob/0]\n");
  EXPECT_EQ(s.items.size(), 6u);
}

}  // namespace
}  // namespace reef::compiler
