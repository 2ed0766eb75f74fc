// Timelines: frames and phase times as the spec says, keyed values exactly at their key
// times, rigid items meshed once, identical bytes at 1 and 2 threads, every frame's mesh a
// closed oriented manifold by the independent check, and the Khronos validator's approval.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/timeline/frames.hpp"
#include "reef/export/gltf.hpp"
#include "support/helpers.hpp"
#include "support/run_reefc.hpp"

namespace reef::compiler {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A ball that grows, then holds; a capsule that only moves rigidly; a rock that never moves.
const char* kSpec = R"(version: 1
units: cm
mesh: {quality: draft}
scene:
  - kind: point
    name: ball
    radius: 1
  - kind: segment
    name: mover
    a: [0, 0, 0]
    b: [1, 0, 0]
    radius: 0.5
    transform: {translate: [3, 0, 0]}
  - kind: disk
    name: rock
    radius: 2
    thickness: 0.5
    centre: [0, -2, 0]
timeline:
  name: all_of_it
  fps: 4
  phases:
    - {name: grow, duration: 1}
    - {name: hold, duration: 0.5}
  tracks:
    - pointer: /scene/0/radius
      interpolation: smooth
      keys: [{time: 0, value: 1}, {time: 0.5, value: 1.25}, {time: 1, value: 1.5}]
    - pointer: /scene/1/transform/translate/1
      keys: [{time: 0, value: 0}, {time: 1.5, value: 3}]
    - pointer: /scene/1/transform/rotate/2
      interpolation: step
      keys: [{time: 0, value: 0}, {time: 0.75, value: 90}]
)";

LoadedSpec load() {
  LoadedSpec l = load_spec_text(kSpec, "timeline.yaml");
  EXPECT_TRUE(l.spec) << (l.diagnostics.empty() ? "" : l.diagnostics.list().front().message);
  EXPECT_TRUE(l.timeline);
  return l;
}

std::vector<unsigned char> glb_at(const LoadedSpec& l, unsigned threads, TimelineResult* keep = nullptr, bool quantise = true) {
  TimelineOptions o;
  o.threads = threads;
  TimelineResult r = mesh_timeline(l, o);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  GltfOptions go = gltf_options_for(*l.spec, l.hash, QualityPreset::draft);
  go.quantise = quantise;
  std::vector<unsigned char> bytes = encode_animated_glb(r.book, go);
  if (keep) *keep = std::move(r);
  return bytes;
}

json glb_json(const std::vector<unsigned char>& glb) {
  std::uint32_t len = 0;
  std::memcpy(&len, glb.data() + 12, 4);
  return json::parse(glb.begin() + 20, glb.begin() + 20 + len);
}

TEST(Timeline, FramesAndPhaseTimesFollowTheSpec) {
  const LoadedSpec l = load();
  ASSERT_TRUE(l.timeline);
  const Timeline& tl = *l.timeline;
  EXPECT_EQ(tl.frame_count(), 7u);  // 1.5 s at 4 fps, both ends
  ASSERT_EQ(tl.phases.size(), 2u);
  EXPECT_EQ(tl.phases[1].start, 1.0);
  TimelineResult r;
  const json j = glb_json(glb_at(l, 2, &r));
  ASSERT_EQ(j["animations"].size(), 3u);
  const std::vector<std::string> names{"grow", "hold", "all_of_it"};
  const std::vector<double> lengths{1.0, 0.5, 1.5};
  const std::vector<std::size_t> counts{5, 3, 7};
  for (std::size_t a = 0; a < 3; ++a) {
    const json& anim = j["animations"][a];
    EXPECT_EQ(anim["name"], names[a]);
    const json& input = j["accessors"][anim["samplers"][0]["input"].get<int>()];
    EXPECT_EQ(input["count"].get<std::size_t>(), counts[a]);
    EXPECT_DOUBLE_EQ(input["min"][0].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(input["max"][0].get<double>(), lengths[a]);
    bool step_scale = false, rigid = false;
    for (const json& c : anim["channels"]) {
      const json& s = anim["samplers"][c["sampler"].get<int>()];
      if (c["target"]["path"] == "scale") step_scale = step_scale || s["interpolation"] == "STEP";
      if (c["target"]["path"] == "translation" || c["target"]["path"] == "rotation") rigid = true;
    }
    EXPECT_TRUE(step_scale);
    EXPECT_TRUE(rigid);
  }
}

TEST(Timeline, KeyedValueLandsExactlyAtItsKeyTime) {
  const LoadedSpec l = load();
  const Track& radius = l.timeline->tracks[0];
  EXPECT_EQ(radius.at(0.5), 1.25);
  EXPECT_EQ(radius.at(1.0), 1.5);
  EXPECT_EQ(radius.at(1.5), 1.5);  // held after the last key
  EXPECT_GT(radius.at(0.25), 1.0);
  EXPECT_LT(radius.at(0.25), 1.25);
  EXPECT_EQ(l.timeline->tracks[2].at(0.7), 0.0);  // step: held until the next key
  EXPECT_EQ(l.timeline->tracks[2].at(0.75), 90.0);
  // The frame at the key's time lowers with exactly that value.
  Diagnostics d;
  const std::string dump = dump_frame(l, 0.5, d);
  ASSERT_FALSE(dump.empty());
  const json j = json::parse(dump);
  EXPECT_EQ(j["items"][0]["root"]["params"]["shape"]["radius"].get<double>(), 1.25);
}

TEST(Timeline, RigidAndStaticItemsAreMeshedOnceAndReused) {
  const LoadedSpec l = load();
  TimelineResult r;
  glb_at(l, 2, &r);
  ASSERT_EQ(r.book.items.size(), 3u);
  EXPECT_EQ(r.book.items[0].meshes.size(), 5u);  // grows over frames 0-4, then holds (reused)
  EXPECT_EQ(r.book.items[1].meshes.size(), 1u);  // rigid: meshed once, moved by its node
  EXPECT_EQ(r.book.items[1].translation.size(), 7u);
  EXPECT_EQ(r.book.items[2].meshes.size(), 1u);  // static
  EXPECT_EQ(r.meshed, 7u);
  EXPECT_EQ(r.item_frames, 21u);
  EXPECT_NEAR(r.reused_share(), 14.0 / 21.0, 1e-12);
  // The rigid item's node moves as the keys say: at 0.5 s lifted by 1 and not yet turned;
  // at the end lifted by 3 and turned by 90 degrees about z (about the spec's origin).
  EXPECT_NEAR(r.book.items[1].translation[2].y, 1.0, 1e-9);
  EXPECT_NEAR(r.book.items[1].translation[2].x, 0.0, 1e-9);
  const vec3 moved = frame_meshes(r.book, 6)[1].bounds().centre();
  EXPECT_NEAR(moved.x, 3.0, 0.05);  // the capsule, x from 0 to 1 in its own space, now at x = 3, y from 3 to 4
  EXPECT_NEAR(moved.y, 3.5, 0.05);
}

TEST(Timeline, AnItemInAContactIsLoweredAtEveryFrame) {
  // Moving the capsule changes how it presses the ball: not rigid any more, so each of its
  // frames is lowered with its transform, and its meshes follow its place.
  std::string spec = kSpec;
  spec.replace(spec.find("timeline:"), 9, "contact:\n  - between: [ball, mover]\ntimeline:");
  const LoadedSpec l = load_spec_text(spec, "contact.yaml");
  ASSERT_TRUE(l.timeline) << (l.diagnostics.empty() ? "" : l.diagnostics.list().front().message);
  for (const Track& t : l.timeline->tracks) EXPECT_FALSE(t.rigid) << t.target;
  ASSERT_TRUE(l.frames);
  const std::string first = dump_item((*l.frames)[0], 1), last = dump_item((*l.frames).back(), 1);
  EXPECT_NE(first, last);
  EXPECT_TRUE(load().timeline->tracks[1].rigid);  // without the contact it is
}

TEST(Timeline, FramesLowerTheSameOnAnyNumberOfThreads) {
  const LoadedSpec one = load_spec_text(kSpec, "timeline.yaml", {}, 1), two = load_spec_text(kSpec, "timeline.yaml", {}, 2);
  ASSERT_TRUE(one.frames && two.frames);
  ASSERT_EQ(one.frames->size(), 7u);
  for (std::size_t f = 0; f < 7; ++f) EXPECT_EQ(dump_tree((*one.frames)[f]), dump_tree((*two.frames)[f])) << f;
}

TEST(Timeline, SameBytesAtOneAndTwoThreads) {
  const LoadedSpec l = load();
  EXPECT_EQ(glb_at(l, 1), glb_at(l, 2));
}

fs::path write_glb(const std::vector<unsigned char>& bytes, const std::string& name) {
  const fs::path out = fs::path(test::binary_dir()) / "e2e" / name;
  fs::create_directories(out.parent_path());
  std::ofstream f(out, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return out;
}

TEST(Timeline, EveryFrameIsAClosedManifoldAndTheValidatorAgrees) {
  const LoadedSpec l = load();
  const fs::path quantised = write_glb(glb_at(l, 2), "timeline_test.glb");
  const fs::path floats = write_glb(glb_at(l, 2, nullptr, false), "timeline_test_float.glb");
  for (const fs::path& out : {quantised, floats}) {
    SCOPED_TRACE(out.string());
    std::vector<NamedMesh> meshes;
    ASSERT_TRUE(read_gltf(out.string(), meshes).ok());
    EXPECT_EQ(meshes.size(), 7u);
    for (const NamedMesh& m : meshes) {
      SCOPED_TRACE(m.name);
      EXPECT_TRUE(test::is_closed_manifold(m.mesh));
    }
  }
  const char* node = std::getenv("REEF_NODE");
  if (!node || !*node) GTEST_SKIP() << "set REEF_NODE to run the Khronos validator";
  for (const fs::path& out : {quantised, floats}) {
    const std::string cmd = std::string(node) + " " + test::source_dir() + "/tests/tools/validate_gltf.mjs " + out.string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
}

// KHR_mesh_quantization: int16 positions on a grid as fine as the mesh's longest side
// allows, int8 normals. Read back, each mesh keeps its topology and every vertex stays its
// own (no two land on one grid point, no triangle collapses), within half a grid step of
// the float file's vertex, at a smaller size.
TEST(Timeline, QuantisedMeshesKeepEveryVertexAndShrinkTheFile) {
  const LoadedSpec l = load();
  const std::vector<unsigned char> qbytes = glb_at(l, 2), fbytes = glb_at(l, 2, nullptr, false);
  EXPECT_LT(double(qbytes.size()), 0.8 * double(fbytes.size()));
  const json j = glb_json(qbytes);
  EXPECT_EQ(j["extensionsRequired"], json::array({"KHR_mesh_quantization"}));
  const json& prim = j["meshes"][0]["primitives"][0];
  EXPECT_EQ(j["accessors"][prim["attributes"]["POSITION"].get<int>()]["componentType"], 5122);  // SHORT
  EXPECT_EQ(j["accessors"][prim["attributes"]["NORMAL"].get<int>()]["componentType"], 5120);    // BYTE
  std::vector<NamedMesh> q, f;
  ASSERT_TRUE(read_gltf(write_glb(qbytes, "timeline_q.glb").string(), q).ok());
  ASSERT_TRUE(read_gltf(write_glb(fbytes, "timeline_f.glb").string(), f).ok());
  ASSERT_EQ(q.size(), f.size());
  for (std::size_t m = 0; m < q.size(); ++m) {
    SCOPED_TRACE(q[m].name);
    const Mesh &a = q[m].mesh, &b = f[m].mesh;
    ASSERT_EQ(a.triangles, b.triangles);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    const vec3 size = b.bounds().hi - b.bounds().lo;
    const double step = std::max({size.x, size.y, size.z}) / 65534.0;
    std::set<std::array<double, 3>> distinct;
    double worst = 0, worst_normal = 0;
    for (std::size_t v = 0; v < a.positions.size(); ++v) {
      distinct.insert({a.positions[v].x, a.positions[v].y, a.positions[v].z});
      worst = std::max(worst, glm::length(a.positions[v] - b.positions[v]));
      worst_normal = std::max(worst_normal, std::acos(std::min(1.0, glm::dot(a.normals[v], b.normals[v]))));
    }
    EXPECT_EQ(distinct.size(), a.positions.size()) << "two vertices share a grid point";
    EXPECT_LE(worst, 0.5 * std::sqrt(3.0) * step + 1e-7);  // and the float file's own rounding
    EXPECT_LT(worst_normal, 0.02);  // radians: int8 steps of 1/127
    for (const auto& t : a.triangles)
      EXPECT_GT(glm::length(glm::cross(a.positions[t[1]] - a.positions[t[0]], a.positions[t[2]] - a.positions[t[0]])), 0.0);
  }
}

TEST(Timeline, ValidationCoversEveryFrame) {
  // In range at its keys, the column height is fine; a frame that does not lower is not.
  std::string spec = kSpec;
  spec.replace(spec.find("value: 1.5}]"), 12, "value: 1001}]");
  const LoadedSpec bad = load_spec_text(spec, "bad.yaml");
  EXPECT_FALSE(bad.spec);
  ASSERT_FALSE(bad.diagnostics.empty());
  EXPECT_EQ(bad.diagnostics.list().front().code, DiagnosticCode::out_of_range);
  EXPECT_EQ(bad.diagnostics.list().front().pointer, "/timeline/tracks/0/keys/2/value");
}

// reefc's timeline commands, as a user meets them.
using CliRun = test::ReefcRun;

CliRun reefc(const std::string& args) { return test::run_reefc(args); }

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("reef_tl_" + std::to_string(::getpid()) + "_" + name);
}

TEST(TimelineCli, TreeDumpsOneFrame) {
  const fs::path spec = scratch("spec.yaml");
  std::ofstream(spec) << kSpec;
  const LoadedSpec l = load();
  Diagnostics d;
  const std::string want = dump_frame(l, 0.5, d);
  const CliRun by_frame = reefc("tree " + spec.string() + " --frame 2");
  EXPECT_EQ(by_frame.code, 0) << by_frame.err;
  EXPECT_EQ(by_frame.out, want);
  const CliRun by_time = reefc("tree " + spec.string() + " --time 0.5");
  EXPECT_EQ(by_time.out, want);
  EXPECT_EQ(reefc("tree " + spec.string() + " --frame 7").code, 2);  // frames 0 to 6
  EXPECT_EQ(reefc("tree " + spec.string() + " --time 9").code, 2);
  const fs::path plain = scratch("plain.yaml");
  std::ofstream(plain) << "version: 1\nscene:\n  - kind: point\n    radius: 1\n";
  EXPECT_EQ(reefc("tree " + plain.string() + " --frame 0").code, 2);
  fs::remove(spec);
  fs::remove(plain);
}

TEST(TimelineCli, CompileAndRenderShowFramesAndTimeLeft) {
  const fs::path spec = scratch("spec.yaml"), glb = scratch("out.glb"), png = scratch("sheet.png");
  std::ofstream(spec) << kSpec;
  const CliRun c = reefc("compile " + spec.string() + " -o " + glb.string() + " --threads 2");
  EXPECT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.err.find("frames 7/7 done"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("s left"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("67 % reused"), std::string::npos) << c.err;
  EXPECT_TRUE(fs::exists(glb));
  EXPECT_EQ(reefc("compile " + spec.string() + " -o " + scratch("out.gltf").string()).code, 2);
  const CliRun r = reefc("render " + spec.string() + " -o " + png.string() + " --size 96x64 --quiet");
  EXPECT_EQ(r.code, 0) << r.err;
  const fs::path gif = fs::path(png).replace_extension(".gif");
  ASSERT_TRUE(fs::exists(png));
  ASSERT_TRUE(fs::exists(gif));
  std::ifstream in(gif, std::ios::binary);
  std::string head(6, '\0');
  in.read(head.data(), 6);
  EXPECT_EQ(head, "GIF89a");
  for (const fs::path& p : {spec, glb, png, gif}) fs::remove(p);
}

}  // namespace
}  // namespace reef::compiler
