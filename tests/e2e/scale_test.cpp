// Many scene items: meshed side by side with the same bytes at any thread count, alike
// items sharing one glTF mesh, and `compile --shard K/N` parts that `reefc merge` puts back
// into the very bytes of the whole.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>

#include "reef/compiler/api.hpp"
#include "reef/compiler/api/pipeline.hpp"
#include "reef/compiler/compile.hpp"
#include "reef/compiler/mesh_in_order.hpp"
#include "reef/export/gltf.hpp"
#include "reef/export/gltf_stream.hpp"
#include "support/helpers.hpp"
#include "support/read_text.hpp"
#include "support/run_reefc.hpp"
#include "support/spec_helpers.hpp"

namespace reef {
namespace {

namespace fs = std::filesystem;
using test::read_text;

struct Folder {
  fs::path path;
  explicit Folder(const std::string& name) : path(fs::temp_directory_path() / ("reef_scale_" + std::to_string(::getpid()) + "_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
};

// Blobs of two balls, each item its own second radius (radius[i]), each turned and moved
// apart by its own transform: a fraction of a second per item at draft.
std::string blobs(const std::vector<double>& radius, const std::string& quality = "draft") {
  std::string s = "version: 1\nseed: 3\nmesh: {quality: " + quality + "}\nscene:\n";
  for (std::size_t i = 0; i < radius.size(); ++i)
    s += "  - kind: sum\n    name: blob_" + std::to_string(i) + "\n    colour: '#c04020'\n    transform: {translate: [" +
         std::to_string(4 * i) + ", 0, " + std::to_string(i % 2) + "], rotate: [0, " + std::to_string(25 * i) + ", 10]}\n" +
         "    children:\n      - {kind: point, radius: 1}\n      - {kind: point, radius: " + std::to_string(radius[i]) +
         ", transform: {translate: [0.9, 0.2, 0]}}\n";
  return s;
}

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

test::ReefcRun reefc(const std::string& args) { return test::run_reefc(args); }

nlohmann::json glb_json(const std::string& bytes) {
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + n);
}

void expect_valid(const std::string& path) {
  const char* node = std::getenv("REEF_NODE");
  if (!node || !*node) return;  // ctest sets it on every test
  const std::string cmd = std::string("'") + node + "' '" + test::source_dir() + "/tests/tools/validate_gltf.mjs' '" + path + "' >/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(Scale, ManyItemsGiveTheSameBytesOnOneTwoAndThreeThreads) {
  const Folder f("threads");
  const std::string spec = write(f.path / "blobs.yaml", blobs({0.5, 0.6, 0.7, 0.6, 0.8, 0.55, 0.65}));
  std::string first;
  for (const char* threads : {"1", "2", "3"}) {
    const std::string out = f / (std::string("t") + threads + ".glb");
    const test::ReefcRun r = reefc("compile " + spec + " -q --threads " + threads + " -o " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    if (first.empty()) first = read_text(out);
    else EXPECT_TRUE(read_text(out) == first) << threads << " threads wrote other bytes";
  }
  EXPECT_EQ(glb_json(first)["nodes"].size(), 7u);
  EXPECT_EQ(glb_json(first)["meshes"].size(), 6u);  // items 1 and 3 are alike
}

TEST(Scale, AlikeItemsShareOneMeshAndAChangedParameterGivesTwo) {
  const Folder f("alike");
  const std::string same = write(f.path / "same.yaml", blobs({0.6, 0.6}));
  const std::string other = write(f.path / "other.yaml", blobs({0.6, 0.61}));
  ASSERT_EQ(reefc("compile " + same + " -q -o " + f / "same.glb").code, 0);
  ASSERT_EQ(reefc("compile " + other + " -q -o " + f / "other.glb").code, 0);
  const nlohmann::json shared = glb_json(read_text(f / "same.glb")), apart = glb_json(read_text(f / "other.glb"));
  ASSERT_EQ(shared["nodes"].size(), 2u);
  EXPECT_EQ(shared["meshes"].size(), 1u);
  EXPECT_EQ(shared["nodes"][0]["mesh"], 0);
  EXPECT_EQ(shared["nodes"][1]["mesh"], 0);
  EXPECT_EQ(apart["meshes"].size(), 2u);
  EXPECT_LT(read_text(f / "same.glb").size() * 10, read_text(f / "other.glb").size() * 7);  // one mesh's bytes, not two
  expect_valid(f / "same.glb");
  // Each node shows the one mesh where its own item stands: item 1's surface is item 0's
  // moved by item 1's transform after undoing item 0's.
  std::vector<NamedMesh> back, alone;
  ASSERT_TRUE(read_gltf(f / "same.glb", back).ok());
  ASSERT_TRUE(read_gltf(f / "other.glb", alone).ok());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(test::is_closed_manifold(back[0].mesh));
  const compiler::CompiledSpec spec = test::compile_text(blobs({0.6, 0.6}));
  const mat4 to0 = std::get<Affine>(spec.tree.node(spec.items[0].root).data).forward;
  const mat4 to1 = std::get<Affine>(spec.tree.node(spec.items[1].root).data).forward;
  const double mpu = spec.tree.metres_per_unit;
  const mat4 one_from_zero = to1 * glm::inverse(to0);
  ASSERT_EQ(back[0].mesh.positions.size(), back[1].mesh.positions.size());
  double worst = 0;
  for (std::size_t i = 0; i < back[0].mesh.positions.size(); ++i) {
    const vec3 moved = mpu * vec3(one_from_zero * glm::dvec4(back[0].mesh.positions[i] / mpu, 1.0));
    worst = std::max(worst, glm::length(moved - back[1].mesh.positions[i]));
  }
  EXPECT_LT(worst, 1e-6) << "metres";
  // And it lies where the unshared item 0 lies (the same field, meshed in its own frame).
  const Box a = back[0].mesh.bounds(), b = alone[0].mesh.bounds();
  EXPECT_LT(glm::length(a.lo - b.lo) + glm::length(a.hi - b.hi), 0.002) << "metres";
}

// The whole at once, then N shards merged: the same bytes.
void expect_shards_merge_to_whole(const Folder& f, const std::string& spec, unsigned n, const std::string& extra = "") {
  const std::string whole = f / "whole.glb";
  if (!fs::exists(whole)) {
    ASSERT_EQ(reefc("compile " + spec + " -q " + extra + " -o " + whole).code, 0);
  }
  std::string parts;
  std::set<std::size_t> items;
  for (unsigned k = 1; k <= n; ++k) {
    const std::string part = f / ("part-" + std::to_string(k) + "of" + std::to_string(n) + ".glb");
    const test::ReefcRun r = reefc("compile " + spec + " -q " + extra + " --shard " + std::to_string(k) + "/" + std::to_string(n) + " -o " + part);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = glb_json(read_text(part));
    EXPECT_EQ(j["asset"]["extras"]["shard"], std::to_string(k) + "/" + std::to_string(n));
    for (const auto& node : j["nodes"]) EXPECT_TRUE(items.insert(std::stoul(node["extras"]["item"].get<std::string>())).second);
    parts += " " + part;
  }
  const std::string merged = f / ("merged" + std::to_string(n) + ".glb");
  const test::ReefcRun m = reefc("merge" + parts + " -o " + merged);
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(items.size(), glb_json(read_text(whole))["nodes"].size());
  EXPECT_TRUE(read_text(merged) == read_text(whole)) << n << " shards merged are not the whole's bytes";
}

TEST(Scale, TwoAndThreeShardsMergeToTheWholesBytes) {
  const Folder f("shards");
  const std::string spec = write(f.path / "blobs.yaml", blobs({0.5, 0.6, 0.7, 0.6, 0.8, 0.55, 0.65}));
  expect_shards_merge_to_whole(f, spec, 2);
  expect_shards_merge_to_whole(f, spec, 3);
  expect_valid(f / "merged3.glb");
  // The parts in any order on the command line make the same file.
  ASSERT_EQ(reefc("merge " + f / "part-3of3.glb" + " " + f / "part-1of3.glb" + " " + f / "part-2of3.glb" + " -o " + f / "m.glb").code, 0);
  EXPECT_TRUE(read_text(f / "m.glb") == read_text(f / "whole.glb"));
}

TEST(Scale, TidePoolAtDraftInTwoShardsMergesToTheWhole) {
  const Folder f("tide");
  expect_shards_merge_to_whole(f, test::source_dir() + "/examples/tide_pool.yaml", 2, "--quality draft");
}

TEST(Scale, MergeRefusesPartsThatMakeNoWhole) {
  const Folder f("refuse");
  const std::string spec = write(f.path / "blobs.yaml", blobs({0.5, 0.6, 0.7}));
  const std::string other = write(f.path / "other.yaml", blobs({0.5, 0.6, 0.75}));
  for (const std::string& s : {std::string("1/2"), std::string("2/2")})
    ASSERT_EQ(reefc("compile " + spec + " -q --shard " + s + " -o " + f / ("p" + s.substr(0, 1) + ".glb")).code, 0);
  ASSERT_EQ(reefc("compile " + other + " -q --shard 2/2 -o " + f / "o2.glb").code, 0);
  ASSERT_EQ(reefc("compile " + spec + " -q --shard 2/2 --quality preview -o " + f / "q2.glb").code, 0);
  ASSERT_EQ(reefc("compile " + spec + " -q -o " + f / "whole.glb").code, 0);
  std::ofstream(f / "junk.glb") << "not a glb";
  const std::string p1 = f / "p1.glb", p2 = f / "p2.glb";
  struct Case {
    std::string args, message;
    int code;
  };
  const std::vector<Case> cases{
      {p1, "shard 2/2 missing (given: shards 1)", 1},
      {p1 + " " + p1 + " " + p2, "are both shard 1/2", 1},
      {p1 + " " + f / "o2.glb", "are parts of different specs or options: spec_hash", 1},
      {p1 + " " + f / "q2.glb", "are parts of different specs or options: quality is", 1},
      {p1 + " " + f / "whole.glb", "is not a part written by reefc compile --shard K/N", 1},
      {p1 + " " + f / "junk.glb", "not a glTF binary", 1},
      {p1 + " " + f / "absent.glb", "cannot read", 2},
  };
  for (const Case& c : cases) {
    const test::ReefcRun r = reefc("merge " + c.args + " -o " + f / "out.glb");
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(f / "out.glb")) << c.args;
  }
  const test::ReefcRun html = reefc("merge " + p1 + " " + p2 + " -o " + f / "out.html");
  EXPECT_EQ(html.code, 2) << html.err;
  EXPECT_NE(html.err.find("merge writes a .glb"), std::string::npos) << html.err;
  // The trivial alternative is refused, the right parts are not.
  EXPECT_EQ(reefc("merge " + p2 + " " + p1 + " -o " + f / "out.glb").code, 0);
}

TEST(Scale, ShardRefusalsComeBeforeAnyMeshing) {
  const Folder f("usage");
  const std::string spec = write(f.path / "blobs.yaml", blobs({0.5, 0.6, 0.6}));
  struct Case {
    std::string shard, output, message;
    bool parallel = false;
    std::optional<long> frame = std::nullopt;
    std::string spec = "";
  };
  const std::string timeline = test::source_dir() + "/examples/escape_response.yaml";
  const std::vector<Case> cases{
      {"0/2", f / "x.glb", "--shard must be K/N with 1 <= K <= N"},
      {"3/2", f / "x.glb", "--shard must be K/N with 1 <= K <= N"},
      {"1", f / "x.glb", "--shard must be K/N"},
      {"1/2", f / "x.html", "--shard writes a .glb part"},
      {"1/2", f / "x.gltf", "--shard writes a .glb part"},
      {"1/2", f / "x.glb", "does not go with --unreproducible-parallel-mesh", true},
      {"1/2", f / "x.glb", "not with --frame or --time", false, 3, timeline},
      {"1/2", f / "x.glb", "has a timeline", false, std::nullopt, timeline},
      {"3/3", f / "x.glb", "makes 2 distinct meshes, too few for 3 shards"},
  };
  for (const Case& c : cases) {
    compiler::CompileRequest r;
    r.spec = c.spec.empty() ? spec : c.spec;
    r.output = c.output;
    r.shard = c.shard;
    r.quiet = true;
    r.parallel_mesher = c.parallel;
    r.frame = c.frame;
    std::size_t meshed = 0;
    r.on_mesh = [&](const std::string&) { ++meshed; };
    testing::internal::CaptureStderr();
    const compiler::ExitCode code = compiler::run_compile(r);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, compiler::ExitCode::usage) << c.shard << " " << c.output << "\n" << err;
    EXPECT_NE(err.find(c.message), std::string::npos) << err;
    EXPECT_EQ(meshed, 0u);
    EXPECT_FALSE(fs::exists(c.output));
  }
}

// Every item in one shard, alike items in the same one, and the estimated costs spread so
// that no shard carries more than another by over the costliest single mesh.
TEST(Scale, ShardsShareOutWholeGroupsByTheirEstimatedCost) {
  std::vector<double> radius;
  for (int i = 0; i < 12; ++i) radius.push_back(0.5 + 0.05 * (i % 5));
  std::string text = blobs(radius);
  // One item of many primitives: the costliest, alone in its shard.
  text += "  - kind: union\n    name: many\n    pieces: any\n    children:\n";
  for (int i = 0; i < 12; ++i) text += "      - {kind: point, radius: 0.5, transform: {translate: [" + std::to_string(3 * i) + ", 9, 0]}}\n";
  const compiler::CompiledSpec spec = test::compile_text(text);
  const std::vector<std::size_t> first = compiler::alike_items(spec);
  EXPECT_EQ(compiler::distinct_meshes(spec), 6u);  // five radii, and the union
  EXPECT_GT(compiler::item_cost(spec, 12), 5 * compiler::item_cost(spec, 0));
  for (std::uint32_t n : {1u, 2u, 3u, 4u}) {
    std::vector<int> owner(spec.items.size(), 0);
    std::vector<double> load;
    double costliest = 0;
    for (std::uint32_t k = 1; k <= n; ++k) {
      double sum = 0;
      for (std::size_t i : compiler::shard_items(spec, k, n)) {
        EXPECT_EQ(owner[i], 0) << "item " << i << " in two shards";
        owner[i] = int(k);
        if (first[i] == i) sum += compiler::item_cost(spec, i);
        costliest = std::max(costliest, compiler::item_cost(spec, i));
      }
      load.push_back(sum);
    }
    for (std::size_t i = 0; i < owner.size(); ++i) {
      EXPECT_NE(owner[i], 0) << "item " << i << " in no shard of " << n;
      EXPECT_EQ(owner[i], owner[first[i]]) << "item " << i << " apart from the item it is alike";
    }
    EXPECT_LE(*std::max_element(load.begin(), load.end()) - *std::min_element(load.begin(), load.end()), costliest) << n;
  }
  EXPECT_EQ(compiler::shard_items(spec, 1, 4), std::vector<std::size_t>{12});  // the costly one alone
}

// A slow anemone first, then `balls` distinct balls (each a few milliseconds at draft): while
// one thread meshes the anemone, the others would finish every ball, each held until the
// anemone's turn, unless the meshing waits.
std::string slow_first(int balls) {
  std::string s = "version: 1\nseed: 3\nmesh: {quality: draft}\nscene:\n  - {kind: stomphia_coccinea, name: slow}\n";
  for (int i = 0; i < balls; ++i)
    s += "  - {kind: point, name: ball_" + std::to_string(i) + ", radius: " + std::to_string(0.5 + 0.01 * i) +
         ", transform: {translate: [" + std::to_string(4 * i + 20) + ", 0, 0]}}\n";
  return s;
}

TEST(Scale, MeshesHandedOutInOrderAreHeldAFewAtATimeWhereHoldingAllHoldsEveryOne) {
  const compiler::CompiledSpec spec = test::compile_text(slow_first(30));
  compiler::CompileOptions two;
  two.threads = 2;
  compiler::MeshingStats held, streamed;
  std::vector<std::size_t> order;
  compiler::InOrder all;  // mesh_spec's way: every mesh kept to the end
  all.done = [&](std::vector<compiler::ItemMesh>&, std::size_t) {};
  compiler::mesh_spec_in_order(spec, two, all, &held);
  EXPECT_EQ(held.meshes, 31u);
  EXPECT_EQ(held.most_held, 31u);
  compiler::InOrder in_order;
  in_order.ahead_per_thread = compiler::kMeshesAheadPerThread;
  in_order.done = [&](std::vector<compiler::ItemMesh>& results, std::size_t k) {
    order.push_back(k);
    EXPECT_TRUE(results[k].result.status.ok()) << results[k].result.status.message;
    EXPECT_FALSE(results[k].result.mesh.triangles.empty()) << k;  // at hand when its turn comes
    for (std::size_t i = 0; i < k; ++i) EXPECT_TRUE(results[i].result.mesh.triangles.empty()) << i << " still held at " << k;
  };
  const std::vector<compiler::ItemMesh> out = compiler::mesh_spec_in_order(spec, two, in_order, &streamed);
  EXPECT_EQ(streamed.meshes, 31u);
  EXPECT_LE(streamed.most_held, 2 * compiler::kMeshesAheadPerThread);
  ASSERT_EQ(order.size(), 31u);
  for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(order[k], k);
  for (const compiler::ItemMesh& m : out) EXPECT_TRUE(m.result.mesh.triangles.empty()) << m.name << " kept";
}

// A hand-out that throws (its writer out of memory, say) on a worker thread stops the
// meshing and reaches the caller as the exception, on one thread or two, with no slot
// handed out after it (a thread's exception would otherwise end the process): four balls,
// then an anemone that one thread is still meshing when the fourth ball's hand-out throws.
TEST(Scale, AHandOutThatThrowsStopsTheMeshingAndReachesTheCaller) {
  std::string text = "version: 1\nseed: 3\nmesh: {quality: draft}\nscene:\n";
  for (int i = 0; i < 10; ++i)
    text += i == 4 ? "  - {kind: stomphia_coccinea, name: slow, transform: {translate: [0, 0, 30]}}\n"
                   : "  - {kind: point, name: ball_" + std::to_string(i) + ", radius: " + std::to_string(0.5 + 0.01 * i) +
                         ", transform: {translate: [" + std::to_string(4 * i + 20) + ", 0, 0]}}\n";
  const compiler::CompiledSpec spec = test::compile_text(text);
  for (unsigned threads : {1u, 2u}) {
    compiler::CompileOptions o;
    o.threads = threads;
    std::vector<std::size_t> handed;
    compiler::InOrder in_order;
    in_order.ahead_per_thread = compiler::kMeshesAheadPerThread;
    in_order.done = [&](std::vector<compiler::ItemMesh>&, std::size_t k) {
      handed.push_back(k);
      if (k == 3) throw std::runtime_error("no room for slot 3");
    };
    try {
      compiler::mesh_spec_in_order(spec, o, in_order);
      ADD_FAILURE() << "no exception on " << threads << " thread(s)";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "no room for slot 3");
    }
    EXPECT_EQ(handed, (std::vector<std::size_t>{0, 1, 2, 3})) << threads << " thread(s)";
  }
}

// A file streamed node by node is the one written of all the nodes at once: shared meshes,
// placements, node extras and quantised attributes included, and a file of no mesh.
TEST(Scale, AStreamedGltfIsByteForByteTheOneWrittenAtOnce) {
  const Folder f("stream");
  const compiler::CompiledSpec spec = test::compile_text(blobs({0.6, 0.7, 0.6, 0.8, 0.6}));
  const std::vector<compiler::ItemMesh> meshes = compiler::mesh_spec(spec, {});
  std::vector<NamedMesh> nodes;
  for (const compiler::ItemMesh& m : meshes) {
    ASSERT_TRUE(m.result.status.ok()) << m.result.status.message;
    NamedMesh nm{m.name, m.result.mesh};
    nm.mesh_of = m.mesh_of;
    nm.placement = m.placement;
    nm.extras["item"] = std::to_string(m.item);
    nodes.push_back(std::move(nm));
  }
  ASSERT_TRUE(nodes[2].mesh_of && nodes[4].mesh_of);
  for (const bool quantise : {false, true})
    for (const std::size_t count : {nodes.size(), std::size_t(0)}) {
      SCOPED_TRACE(std::string(quantise ? "quantised, " : "") + std::to_string(count) + " nodes");
      GltfOptions options = compiler::gltf_options_for(spec, "0123", QualityPreset::draft);
      options.quantise = quantise;
      const std::vector<NamedMesh> some(nodes.begin(), nodes.begin() + std::ptrdiff_t(count));
      for (const char* name : {"s.glb", "s.gltf", "s.bin"}) fs::remove(f / name);
      GltfStream glb(f / "s.glb", options), text(f / "s.gltf", options);
      for (const NamedMesh& nm : some) {
        glb.add(nm);
        text.add(nm);
      }
      EXPECT_FALSE(fs::exists(f / "s.glb"));
      EXPECT_FALSE(fs::exists(f / "s.bin"));
      ASSERT_TRUE(glb.finish().ok());
      ASSERT_TRUE(text.finish().ok());
      const std::vector<unsigned char> whole = encode_gltf(some, options, true).main;
      EXPECT_TRUE(read_text(f / "s.glb") == std::string(whole.begin(), whole.end()));
      const GltfBytes parts = encode_gltf(some, options, false, "s.bin");
      EXPECT_TRUE(read_text(f / "s.gltf") == std::string(parts.main.begin(), parts.main.end()));
      EXPECT_TRUE(read_text(f / "s.bin") == std::string(parts.bin.begin(), parts.bin.end()));
    }
  // An unfinished stream leaves nothing.
  fs::remove(f / "s.glb");
  {
    GltfStream dropped(f / "s.glb", compiler::gltf_options_for(spec, "0123", QualityPreset::draft));
    dropped.add(nodes[0]);
  }
  EXPECT_FALSE(fs::exists(f / "s.glb"));
}

// reefc compile writes a .glb as its meshes come, a few held at once, with the very bytes of
// the held path (stdout); the .html page, which embeds the whole .glb, holds every mesh.
TEST(Scale, CompileStreamsItsGlbHoldingAFewMeshesWithTheHeldBytes) {
  const Folder f("streamed");
  const std::string spec = write(f.path / "slow_first.yaml", slow_first(30));
  const test::ReefcRun glb = reefc("compile " + spec + " -q --threads 2 --json -o " + f / "s.glb");
  ASSERT_EQ(glb.code, 0) << glb.err;
  const nlohmann::json summary = nlohmann::json::parse(glb.out);
  EXPECT_EQ(summary["items"].size(), 31u);
  EXPECT_LE(summary["most_meshes_held"].get<std::size_t>(), 2 * compiler::kMeshesAheadPerThread);
  const test::ReefcRun page = reefc("compile " + spec + " -q --threads 2 --json -o " + f / "s.html");
  ASSERT_EQ(page.code, 0) << page.err;
  EXPECT_EQ(nlohmann::json::parse(page.out)["most_meshes_held"], 31);
  // To standard output too: streamed (its binary chunk in $TMPDIR), the file's bytes.
  const test::ReefcRun piped = reefc("compile " + spec + " -q --threads 2 --report -o -");
  ASSERT_EQ(piped.code, 0) << piped.err;
  EXPECT_TRUE(piped.out == read_text(f / "s.glb")) << "the .glb on stdout is not the file's bytes";
  const std::size_t at = piped.err.find("reefc: at most ");
  ASSERT_NE(at, std::string::npos) << piped.err;
  EXPECT_LE(std::stoul(piped.err.substr(at + 15)), 2 * compiler::kMeshesAheadPerThread) << piped.err;
  EXPECT_NE(piped.err.find(" mesh(es) held at once, of 31 items"), std::string::npos) << piped.err;
  // A $TMPDIR that cannot hold the chunk is an I/O error before any meshing, with nothing on stdout.
  const test::ReefcRun no_tmp = test::run_command("CI=true TMPDIR=" + (f / "none") + " " + REEF_REEFC + " compile " + spec + " -o -");
  EXPECT_EQ(no_tmp.code, 2) << no_tmp.err;
  EXPECT_TRUE(no_tmp.out.empty());
  EXPECT_NE(no_tmp.err.find("cannot write into folder '" + (f / "none") + "': No such file or directory"), std::string::npos)
      << no_tmp.err;
  // And in the pipeline itself: a stream that cannot open meshes nothing.
  const compiler::LoadedSpec loaded = compiler::load_spec_text(slow_first(3), "slow_first.yaml");
  ASSERT_TRUE(loaded.spec);
  compiler::MeshStep step;
  step.stream_to = f / "none/s.glb";
  const compiler::Built built = compiler::mesh_loaded(loaded, "slow_first.yaml", step);
  ASSERT_TRUE(built.stream);
  EXPECT_FALSE(built.stream->status().ok());
  EXPECT_TRUE(built.results.empty()) << built.results.size() << " items meshed for a file that cannot be written";
  // A name is read without regard to case: S.GLTF is glTF text, its buffer in S.bin.
  const test::ReefcRun text = reefc("compile " + spec + " -q --threads 2 -o " + f / "S.GLTF");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_EQ(nlohmann::json::parse(read_text(f / "S.GLTF"))["buffers"][0]["uri"], "S.bin");
  EXPECT_EQ(read_text(f / "S.bin").size(), nlohmann::json::parse(read_text(f / "S.GLTF"))["buffers"][0]["byteLength"].get<std::size_t>());
}

}  // namespace
}  // namespace reef
