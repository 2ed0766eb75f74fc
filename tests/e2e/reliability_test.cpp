// Reliability as a user meets it: every limit has its own clear error and exit code 1,
// a killed compile leaves nothing behind, and the same spec gives the same bytes.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "reef/compiler/compile.hpp"
#include "reef/export/gltf.hpp"
#include "support/helpers.hpp"
#include "support/read_text.hpp"

extern char** environ;

namespace reef {
namespace {

using test::read_text;

namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string err;
};

Outcome reefc(const std::string& args) {
  const fs::path err_file = fs::temp_directory_path() / ("reef_rel_err_" + std::to_string(::getpid()));
  const std::string cmd = std::string("CI=true ") + REEF_REEFC + " " + args + " >/dev/null 2>" + err_file.string();
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  o.err.assign(std::istreambuf_iterator<char>(in), {});
  fs::remove(err_file);
  return o;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("reef_rel_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string example(const std::string& name) { return test::source_dir() + "/examples/" + name; }

TEST(Reliability, TimeLimitIsAClearErrorAndWritesNothing) {
  const fs::path out = scratch("timed.glb");
  fs::remove(out);
  const Outcome o = reefc("compile " + example("stomphia_coccinea_72.yaml") + " --quality final --time-limit 0.05 -o " + out.string());
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("time limit"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Reliability, TriangleBudgetIsAClearError) {
  const fs::path out = scratch("budget.glb");
  const std::string spec = write("budget.yaml", "version: 1\nmesh: {max_triangles: 100}\nscene:\n  - kind: point\n    radius: 1\n");
  const Outcome o = reefc("compile " + spec + " -o " + out.string());
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("over the budget of 100"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Reliability, NothingToMeshIsAClearError) {
  const std::string spec = write("empty.yaml",
                                 "version: 1\nscene:\n  - kind: intersection\n    children:\n"
                                 "      - {kind: point, radius: 0.5}\n      - {kind: point, radius: 0.5, centre: [5, 0, 0]}\n");
  const Outcome o = reefc("compile " + spec + " -o " + scratch("empty.glb").string());
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("nothing to mesh"), std::string::npos) << o.err;
}

TEST(Reliability, ASurfaceOutsideTheDeclaredBoundsIsAClearError) {
  const fs::path out = scratch("bounded.glb");
  fs::remove(out);
  // A sphere of radius 1 at the origin: it fits [-2, 2]^3 but not a box that stops at x = 0.5.
  const std::string fits = write("fits.yaml", "version: 1\nmesh: {bounds: {min: [-2, -2, -2], max: [2, 2, 2]}}\n"
                                              "scene:\n  - kind: point\n    radius: 1\n");
  EXPECT_EQ(reefc("compile " + fits + " -o " + out.string()).code, 0);
  fs::remove(out);
  const std::string spills = write("spills.yaml", "version: 1\nmesh: {bounds: {min: [-2, -2, -2], max: [0.5, 2, 2]}}\n"
                                                  "scene:\n  - kind: point\n    radius: 1\n");
  const Outcome o = reefc("compile " + spills + " -o " + out.string());
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("the surface reaches x = 0.99"), std::string::npos) << o.err;  // the mesh, inside the sphere
  EXPECT_NE(o.err.find("beyond the declared bounds (/mesh/bounds/max x = 0.5)"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Reliability, PrimitiveLimitIsAClearError) {
  std::string spec = "version: 1\nscene:\n  - kind: sum\n    children:\n";
  for (int g = 0; g < 3; ++g) {
    spec += "      - kind: sum\n        children:\n";
    for (int i = 0; i < 7000; ++i) spec += "          - {kind: point, radius: 0.1, centre: [" + std::to_string(i % 100) + ", 0, 0]}\n";
  }
  const Outcome o = reefc("validate " + write("many.yaml", spec));
  EXPECT_EQ(o.code, 1);
}

TEST(Reliability, OversizedFileIsAClearError) {
  std::string big = "version: 1\nscene:\n  - {kind: point, radius: 1}\n";
  big += "# " + std::string(5u << 20, 'x') + "\n";
  const std::string spec = write("big.yaml", big);
  const Outcome o = reefc("compile " + spec + " -o " + scratch("big.glb").string());
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("over the limit"), std::string::npos) << o.err;
}

TEST(Reliability, AKilledCompileLeavesTheEarlierFileIntact) {
  const fs::path out = scratch("kept.glb");
  const std::string earlier = "an earlier, good file";
  std::ofstream(out, std::ios::binary) << earlier;
  const std::string spec = example("stomphia_coccinea_72.yaml");
  const std::string out_s = out.string();
  std::vector<std::string> args{REEF_REEFC, "compile", spec, "--quality", "final", "-q", "-o", out_s};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, REEF_REEFC, nullptr, nullptr, argv.data(), environ), 0);
  // Mid-mesh: the final preset meshes for well over this long.
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the compile finished before it could be killed";
  EXPECT_EQ(read_text(out), earlier);
  // Nothing else was left in the folder: no partial file under any name.
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_TRUE(e.path().extension() != ".glb" || e.path() == out) << e.path();
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".reef-"), std::string::npos) << e.path();
}

// Balls that stream out at once, then `slow` anemones that mesh for a while.
std::string balls_then_anemones(int balls, int slow, const std::string& last = "") {
  std::string s = "version: 1\nseed: 3\nmesh: {quality: draft}\nscene:\n";
  for (int i = 0; i < balls; ++i)
    s += "  - {kind: point, name: ball_" + std::to_string(i) + ", radius: " + std::to_string(0.5 + 0.01 * i) +
         ", transform: {translate: [" + std::to_string(4 * i) + ", 0, 0]}}\n";
  for (int i = 0; i < slow; ++i)
    s += "  - {kind: stomphia_coccinea, name: slow_" + std::to_string(i) + ", seed: " + std::to_string(i + 1) +
         ", transform: {translate: [0, 0, " + std::to_string(20 * (i + 1)) + "]}}\n";
  return s + last;
}

// A folder of its own, empty but for what the test puts there.
fs::path own_folder(const std::string& name) {
  const fs::path dir = scratch(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The compile streams its meshes into an unnamed file in the output's folder: when the last
// item fails, after many were written, nothing takes the output's name and nothing is left.
TEST(Reliability, AStreamedCompileThatFailsLateLeavesTheEarlierFileAndNothingElse) {
  const fs::path dir = own_folder("late_failure");
  const std::string spec = (dir / "late.yaml").string();
  std::ofstream(spec) << balls_then_anemones(24, 0, "  - {kind: point, name: one, radius: 1, pieces: 2, transform: {translate: [0, 9, 0]}}\n");
  const fs::path out = dir / "late.glb";
  std::ofstream(out, std::ios::binary) << "an earlier, good file";
  const Outcome o = reefc("compile " + spec + " --threads 2 -o " + out.string());
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("scene item 'one'"), std::string::npos) << o.err;
  EXPECT_EQ(read_text(out), "an earlier, good file");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"late.glb", "late.yaml"}));
  fs::remove_all(dir);
}

// How many bytes the process has written so far into an unnamed file in `dir`
// (O_TMPFILE: /proc shows it as DIR/#INODE (deleted)).
std::uintmax_t unnamed_bytes_in(pid_t pid, const fs::path& dir) {
  std::error_code ec;
  std::uintmax_t most = 0;
  for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    const std::string target = fs::read_symlink(fd.path(), ec).string();
    if (ec || target.rfind((dir / "#").string(), 0) != 0) continue;
    most = std::max(most, fs::file_size(fd.path(), ec));
  }
  return most;
}

TEST(Reliability, AStreamedCompileKilledMidStreamLeavesTheEarlierFileAndNothingElse) {
  const fs::path dir = own_folder("killed_stream");
  const std::string spec = (dir / "stream.yaml").string();
  std::ofstream(spec) << balls_then_anemones(12, 6);
  const fs::path out = dir / "stream.glb";
  std::ofstream(out, std::ios::binary) << "an earlier, good file";
  std::vector<std::string> args{REEF_REEFC, "compile", spec, "--threads", "2", "-q", "-o", out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, REEF_REEFC, nullptr, nullptr, argv.data(), environ), 0);
  // Killed once the balls' bytes are in the unnamed file, while the anemones mesh.
  std::uintmax_t written = 0;
  for (int i = 0; i < 6000 && written == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    written = unnamed_bytes_in(pid, dir);
  }
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the compile finished before it could be killed";
  EXPECT_GT(written, 0u) << "no streamed bytes were seen before the kill";
  EXPECT_EQ(read_text(out), "an earlier, good file");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"stream.glb", "stream.yaml"}));
  fs::remove_all(dir);
}

TEST(Reliability, EveryExampleGivesTheSameBytesAtOneAndTwoThreads) {
  for (const auto& e : fs::directory_iterator(test::source_dir() + "/examples")) {
    if (e.path().extension() != ".yaml") continue;
    // The bed's 300 items mesh one by one through the path that Scale.ManyItemsGiveTheSame-
    // BytesOnOneTwoAndThreeThreads checks, and Bed.TheSameSeedGivesTheSameBed pins its tree:
    // three more compiles of it here would double the sweep.
    if (e.path().stem() == "reef_bed") continue;
    SCOPED_TRACE(e.path().filename().string());
    // Two processes, at 1 and at 2 threads: equal bytes show the run and the thread count
    // both left out of the output.
    std::string first_glb, first_tree;
    for (int run = 0; run < 2; ++run) {
      const std::string threads = run == 1 ? "2" : "1";
      const fs::path glb = scratch("det_" + std::to_string(run) + ".glb");
      const fs::path tree = scratch("det_" + std::to_string(run) + ".json");
      ASSERT_EQ(reefc("compile " + e.path().string() + " -q --threads " + threads + " -o " + glb.string()).code, 0);
      ASSERT_EQ(reefc("tree " + e.path().string() + " -o " + tree.string()).code, 0);
      if (run == 0) {
        first_glb = read_text(glb);
        first_tree = read_text(tree);
        EXPECT_GT(first_glb.size(), 1000u);
      } else {
        EXPECT_TRUE(read_text(glb) == first_glb) << "run " << run << " wrote different .glb bytes";
        EXPECT_TRUE(read_text(tree) == first_tree) << "run " << run << " wrote a different tree";
      }
    }
  }
}

// reefc tunes how glibc hands out memory (prepare_heap_for_meshing); this test process
// does not. The same spec compiled both ways gives the same bytes: no output depends on
// where the allocator puts things.
TEST(Reliability, HowTheHeapIsTunedLeavesTheBytesAlone) {
  for (const char* name : {"stomphia_coccinea_72.yaml", "tide_pool.yaml"}) {
    SCOPED_TRACE(name);
    const fs::path glb = scratch(std::string("heap_") + name + ".glb");
    ASSERT_EQ(reefc("compile " + example(name) + " -q -o " + glb.string()).code, 0);
    const compiler::LoadedSpec loaded = compiler::load_spec(example(name));
    ASSERT_TRUE(loaded.spec);
    compiler::CompileOptions options;
    options.threads = 1;
    std::vector<NamedMesh> named;
    for (const auto& m : compiler::mesh_spec(*loaded.spec, options)) {
      ASSERT_TRUE(m.result.status.ok()) << m.result.status.message;
      named.push_back({m.name, m.result.mesh});
    }
    const GltfBytes bytes =
        encode_gltf(named, compiler::gltf_options_for(*loaded.spec, loaded.hash, loaded.spec->preset), true);
    const std::string in_process(bytes.main.begin(), bytes.main.end());
    EXPECT_TRUE(read_text(glb) == in_process) << "reefc and this process wrote different bytes";
  }
}

}  // namespace
}  // namespace reef
