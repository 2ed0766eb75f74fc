// One pipeline, one writer table: every writer under every command shape (compile, --seeds,
// a timeline, a timeline under --seeds) writes what its file name says, a seed's file is
// byte for byte the plain compile's, stdout takes the one-file writers, and every refused
// combination exits 2 before the mesh step (which the library's hook would see).
#include <gtest/gtest.h>
#include <stb_image.h>
#include <unistd.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "reef/compiler/api.hpp"
#include "reef/compiler/population.hpp"
#include "support/helpers.hpp"
#include "support/read_text.hpp"
#include "support/run_reefc.hpp"
#include "support/timeline_spec.hpp"

namespace reef {
namespace {

namespace fs = std::filesystem;
using test::read_text;
using nlohmann::json;

test::ReefcRun reefc(const std::string& args) { return test::run_reefc(args); }

// A fresh folder per test: ctest runs tests as parallel processes.
struct Folder {
  fs::path path;
  explicit Folder(const std::string& name)
      : path(fs::temp_directory_path() / ("reef_writers_" + std::to_string(::getpid()) + "_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
};

std::string write(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
  return path;
}

// A seeded creature, so that seeds give different files.
const std::string kStatic =
    "version: 1\nseed: 1\nmesh: {quality: draft}\nscene:\n"
    "  - kind: dermasterias_imbricata\n    name: star\n    arms: {count: 5, length: {min: 6, max: 8}}\n"
    "    bumps: {layout: none}\n";

const std::string kTimeline = test::kSmallTimeline;

// The .glb's JSON chunk; null when the bytes are not a .glb.
json glb_json(const std::string& bytes) {
  if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0) return nullptr;
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, sizeof length);
  return json::parse(bytes.substr(20, length), nullptr, false);
}

std::string embedded_glb(const std::string& page) {
  const std::string open = "id=\"reef-glb\">";
  const std::size_t from = page.find(open);
  if (from == std::string::npos) return {};
  const std::size_t end = page.find("</script>", from);
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : page.substr(from + open.size(), end - from - open.size())) {
    const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* at = std::strchr(digits, c);
    if (c == '=' || c == '\n' || !at || !c) continue;
    acc = (acc << 6) | std::uint32_t(at - digits);
    if ((bits += 6) >= 8) out += char((acc >> (bits -= 8)) & 0xff);
  }
  return out;
}

// The written file is what its extension says, and for a timeline it is animated.
void expect_file_is(const std::string& path, bool animated) {
  const std::string bytes = read_text(path);
  const std::string ext = fs::path(path).extension().string();
  SCOPED_TRACE(path);
  json j;
  if (ext == ".glb") {
    ASSERT_EQ(bytes.substr(0, 4), "glTF");
    j = glb_json(bytes);
  } else if (ext == ".gltf") {
    ASSERT_EQ(bytes.substr(0, 1), "{");
    j = json::parse(bytes, nullptr, false);
    ASSERT_TRUE(fs::exists(fs::path(path).replace_extension(".bin")));
  } else if (ext == ".html") {
    std::string head = bytes.substr(0, 14);
    for (char& c : head) c = char(std::tolower(static_cast<unsigned char>(c)));
    ASSERT_EQ(head, "<!doctype html");
    j = glb_json(embedded_glb(bytes));
  } else {
    FAIL() << "unexpected extension";
  }
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["asset"]["version"], "2.0");
  EXPECT_EQ(j.contains("animations"), animated);
}

std::string with_seed(const std::string& text, std::uint32_t seed) {
  std::string e;
  return compiler::text_with_seed(text, *compiler::locate_seed(text, "s.yaml", e), seed);
}

TEST(Writers, EveryWriterUnderPlainCompileWritesWhatItsNameSays) {
  const Folder f("plain");
  const std::string spec = write(f / "star.yaml", kStatic), timeline = write(f / "grow.yaml", kTimeline);
  for (const char* ext : {".glb", ".gltf", ".html"}) {
    const test::ReefcRun r = reefc("compile " + spec + " -q -o " + f / (std::string("star") + ext));
    ASSERT_EQ(r.code, 0) << r.err;
    expect_file_is(f / (std::string("star") + ext), false);
  }
  for (const char* ext : {".glb", ".html"}) {
    const test::ReefcRun r = reefc("compile " + timeline + " -q -o " + f / (std::string("grow") + ext));
    ASSERT_EQ(r.code, 0) << r.err;
    expect_file_is(f / (std::string("grow") + ext), true);
  }
  // The page holds the very .glb; the extension in capitals is the same writer.
  EXPECT_EQ(embedded_glb(read_text(f / "grow.html")), read_text(f / "grow.glb"));
  EXPECT_EQ(embedded_glb(read_text(f / "star.html")), read_text(f / "star.glb"));
  ASSERT_EQ(reefc("compile " + spec + " -q -o " + f / "STAR.GLB").code, 0);
  EXPECT_EQ(read_text(f / "STAR.GLB"), read_text(f / "star.glb"));
}

// Each seed's file, for every writer and for a timeline, is byte for byte what `compile`
// writes for the spec with that seed written in.
TEST(Writers, EveryWriterUnderSeedsIsThePlainCompile) {
  const Folder f("seeds");
  const std::string spec = write(f / "star.yaml", kStatic), timeline = write(f / "grow.yaml", kTimeline);
  const auto check = [&](const std::string& source, const std::string& text, const char* ext, bool animated) {
    const std::string name = fs::path(source).stem().string();
    const test::ReefcRun r =
        reefc("compile " + source + " -q --seeds 1-2 -o '" + f / (std::string("out/{name}-{seed}") + ext) + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    std::vector<std::string> files;
    for (std::uint32_t seed : {1u, 2u}) {
      const std::string out = f / ("out/" + name + "-" + std::to_string(seed) + ext);
      expect_file_is(out, animated);
      const std::string single = write(f / ("single" + std::to_string(seed) + "/" + name + ".yaml"), with_seed(text, seed));
      // The same file names: the page's title is the spec's, a .gltf names its .bin.
      const std::string plain = f / ("single" + std::to_string(seed) + "/" + name + "-" + std::to_string(seed) + ext);
      ASSERT_EQ(reefc("compile " + single + " -q -o " + plain).code, 0);
      EXPECT_EQ(read_text(out), read_text(plain)) << out;
      files.push_back(read_text(out));
    }
    if (!animated) {
      EXPECT_NE(files[0], files[1]) << "the seeds gave the same file";
    }
  };
  for (const char* ext : {".glb", ".gltf", ".html"}) check(spec, kStatic, ext, false);
  for (const char* ext : {".glb", ".html"}) check(timeline, kTimeline, ext, true);
}

// The issue's own case: the escape response under two seeds, each seed's animated file.
TEST(Writers, EscapeResponseUnderSeedsIsEachSeedsAnimatedFile) {
  const Folder f("escape");
  const std::string example = test::source_dir() + "/examples/escape_response.yaml";
  const std::string text = read_text(example);
  const test::ReefcRun r =
      reefc("compile " + example + " -q --quality draft --seeds 1-2 -o '" + f / "tl/{name}-{seed}.glb" + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (std::uint32_t seed : {1u, 2u}) {
    const std::string out = f / ("tl/escape_response-" + std::to_string(seed) + ".glb");
    expect_file_is(out, true);
    EXPECT_GE(glb_json(read_text(out))["animations"].size(), 2u);
    const std::string single = write(f / "single.yaml", with_seed(text, seed));
    ASSERT_EQ(reefc("compile " + single + " -q --quality draft -o " + f / "single.glb").code, 0);
    EXPECT_EQ(read_text(out), read_text(f / "single.glb")) << out;
  }
}

TEST(Writers, StdoutTakesTheOneFileWriters) {
  const Folder f("stdout");
  const std::string spec = write(f / "star.yaml", kStatic);
  ASSERT_EQ(reefc("compile " + spec + " -q -o " + f / "star.glb").code, 0);
  const test::ReefcRun glb = reefc("compile " + spec + " -q -o -");
  ASSERT_EQ(glb.code, 0) << glb.err;
  EXPECT_EQ(glb.out, read_text(f / "star.glb"));
  EXPECT_FALSE(fs::exists("-"));
  const test::ReefcRun page = reefc("compile " + spec + " -q --format html -o -");
  ASSERT_EQ(page.code, 0) << page.err;
  EXPECT_EQ(page.out.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(embedded_glb(page.out), read_text(f / "star.glb"));
  const test::ReefcRun text = reefc("compile " + spec + " -q --format gltf -o -");
  EXPECT_EQ(text.code, 2);
  EXPECT_EQ(text.out, "");
  EXPECT_NE(text.err.find("cannot go to stdout"), std::string::npos) << text.err;
}

// `./out/{...}` after `out/{...}` is the same population: all skipped, one line per seed.
TEST(Writers, ManifestIsKeyedByTheNormalisedPath) {
  const Folder f("normalised");
  write(f / "star.yaml", kStatic);
  const std::string in = "cd " + f.path.string() + " && CI=true " + REEF_REEFC + " compile star.yaml --seeds 1-2 -o ";
  ASSERT_EQ(test::run_command(in + "'out/{name}-{seed}.glb'").code, 0);
  const test::ReefcRun again = test::run_command(in + "'./out/{name}-{seed}.glb'");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("skipping 2 of 2 seeds"), std::string::npos) << again.err;
  std::ifstream manifest(f / "out/manifest.jsonl");
  std::vector<json> lines;
  for (std::string line; std::getline(manifest, line);) lines.push_back(json::parse(line));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["output"], "out/star-1.glb");
  EXPECT_EQ(lines[1]["output"], "out/star-2.glb");
}

struct Refusal {
  std::string args;     // after "compile SPEC"
  std::string message;  // a part of stderr
};

// Every combination no writer carries, refused with exit 2, its reason, and nothing written.
std::vector<Refusal> refusals(const Folder& f) {
  const std::string supported = ".glb  binary glTF";
  return {
      {"-o " + f / "x.obj", supported},
      {"-o " + f / "x.txt", supported},
      {"-o " + f / "x.GLBX", supported},
      {"-o " + f / "x", "it has no extension"},
      {"-o /nonexistent/dir/x.glb", "cannot write into folder '/nonexistent/dir': No such file or directory"},
      {"-o " + f / "x.glb --quality best", "unknown quality 'best'"},
      {"-o - --format gltf", "cannot go to stdout"},
      {"-o - --format obj", "names no writer"},
      {"-o " + f / "x.glb --format html", "names a .glb file"},
      {"-o - --json", "--json prints to stdout"},
      {"--seeds '' -o '" + f / "{seed}.glb" + "'", "--seeds is empty"},
      {"--seeds ' ' -o '" + f / "{seed}.glb" + "'", "--seeds is empty"},
      {"--seeds 1-2 -o '" + f / "{seed}.obj" + "'", supported},
      {"--seeds 1-2 -o '" + f / "{seed}.glb" + "' --quality best", "unknown quality 'best'"},
      {"--shard 1/2 -o " + f / "x.html", "--shard writes a .glb part"},
      {"--manifest " + f / "m.jsonl" + " -o " + f / "x.glb", "--manifest needs --seeds"},
  };
}

TEST(Writers, RefusedCombinationsExitTwoAndWriteNothing) {
  const Folder f("refused");
  const std::string spec = write(f / "star.yaml", kStatic);
  for (const Refusal& r : refusals(f)) {
    const test::ReefcRun run = reefc("compile " + spec + " " + r.args);
    EXPECT_EQ(run.code, 2) << r.args << "\n" << run.err;
    EXPECT_NE(run.err.find(r.message), std::string::npos) << r.args << "\n" << run.err;
    EXPECT_EQ(run.out, "") << r.args;
    // The list of writers reads one to a line: printable, yet its line breaks are real.
    EXPECT_EQ(run.err.find("\\n"), std::string::npos) << r.args << "\n" << run.err;
  }
  const test::ReefcRun obj = reefc("compile " + spec + " -o " + f / "x.obj");
  EXPECT_NE(obj.err.find("supported:\n  .glb  binary glTF"), std::string::npos) << obj.err;
  // Nothing written: no file, no manifest, no folder.
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(f.path)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"star.yaml"});
  // A timeline cannot go where no animation goes, alone or under --seeds.
  const std::string timeline = write(f / "grow.yaml", kTimeline);
  for (const std::string& args : {"-o " + f / "grow.gltf", "--seeds 1-2 -o '" + f / "{seed}.gltf" + "'"}) {
    const test::ReefcRun run = reefc("compile " + timeline + " " + args);
    EXPECT_EQ(run.code, 2) << args;
    EXPECT_NE(run.err.find("cannot carry a timeline's animation"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(".html"), std::string::npos) << run.err;
  }
  const test::ReefcRun png = reefc("render " + spec + " -o " + f / "x.jpg");
  EXPECT_EQ(png.code, 2);
  EXPECT_NE(png.err.find("render writes a .png"), std::string::npos) << png.err;
  EXPECT_FALSE(fs::exists(f / "grow.gltf"));
  EXPECT_FALSE(fs::exists(f / "grow.bin"));
}

// The library's mesh hook sees no mesh step for any refusal, and one for a request that
// goes through (so the count can fail).
TEST(Writers, RefusalsNeverReachTheMeshStep) {
  const Folder f("hook");
  const std::string spec = write(f / "star.yaml", kStatic), timeline = write(f / "grow.yaml", kTimeline);
  std::size_t meshed = 0;
  const auto request = [&](const std::string& source, const std::string& output) {
    compiler::CompileRequest r;
    r.spec = source;
    r.output = output;
    r.quiet = true;
    r.on_mesh = [&](const std::string&) { ++meshed; };
    return r;
  };
  const auto expect_refused = [&](compiler::CompileRequest r) {
    EXPECT_EQ(compiler::run_compile(r), compiler::ExitCode::usage) << r.output;
  };
  for (const char* out : {"x.obj", "x.txt", "x.GLBX", "x"}) expect_refused(request(spec, f / out));
  expect_refused(request(spec, "/nonexistent/dir/x.glb"));
  compiler::CompileRequest bad_quality = request(spec, f / "x.glb");
  bad_quality.quality = "best";
  expect_refused(bad_quality);
  compiler::CompileRequest gltf_out = request(spec, "-");
  gltf_out.format = "gltf";
  expect_refused(gltf_out);
  for (const char* seeds : {"", "  ", "2-1"}) {
    compiler::CompileRequest r = request(spec, f / "{seed}.glb");
    r.seeds = seeds;
    expect_refused(r);
  }
  compiler::CompileRequest seeds_obj = request(spec, f / "{seed}.obj");
  seeds_obj.seeds = "1-2";
  expect_refused(seeds_obj);
  expect_refused(request(timeline, f / "grow.gltf"));
  compiler::CompileRequest timeline_seeds = request(timeline, f / "{seed}.gltf");
  timeline_seeds.seeds = "1-2";
  expect_refused(timeline_seeds);
  EXPECT_EQ(meshed, 0u);
  EXPECT_EQ(compiler::run_compile(request(spec, f / "x.glb")), compiler::ExitCode::ok);
  EXPECT_EQ(meshed, 1u);
  compiler::CompileRequest two = request(spec, f / "{seed}.glb");
  two.seeds = "1-2";
  EXPECT_EQ(compiler::run_compile(two), compiler::ExitCode::ok);
  EXPECT_EQ(meshed, 3u);
}

// --frame N and --time T: one frame of a timeline as an ordinary static file, through the
// same pipeline (any writer); the frame at N/fps seconds is frame N, and frames differ.
TEST(Writers, OneFrameOfATimelineIsAStaticFile) {
  const Folder f("frame");
  const std::string timeline = write(f / "grow.yaml", kTimeline), spec = write(f / "star.yaml", kStatic);
  for (const std::string& args : {"--frame 0 -o " + f / "first.glb", "--frame 6 -o " + f / "last.glb",
                                  "--frame 4 -o " + f / "frame4.glb", "--time 1 -o " + f / "at_1s.glb",
                                  "--frame 6 -o " + f / "last.gltf"}) {
    const test::ReefcRun r = reefc("compile " + timeline + " -q " + args);
    ASSERT_EQ(r.code, 0) << args << "\n" << r.err;
  }
  for (const char* out : {"first.glb", "last.glb", "last.gltf"}) expect_file_is(f / out, false);
  EXPECT_EQ(glb_json(read_text(f / "last.glb"))["nodes"].size(), 3u);  // ball, capsule, rock
  EXPECT_NE(read_text(f / "first.glb"), read_text(f / "last.glb"));
  EXPECT_EQ(read_text(f / "at_1s.glb"), read_text(f / "frame4.glb"));  // fps 4: frame 4 is at 1 s
  const std::vector<Refusal> refused{
      {timeline + " --frame 7 -o " + f / "x.glb", "--frame must be from 0 to 6, found 7"},
      {timeline + " --time 2 -o " + f / "x.glb", "--time must be from 0 to 1.5 s, found 2"},
      {spec + " --frame 0 -o " + f / "x.glb", "need a spec with a timeline"},
      {timeline + " --frame 0 --seeds 1-2 -o '" + f / "{seed}.glb" + "'", "do not go with --seeds"},
  };
  for (const Refusal& r : refused) {
    const test::ReefcRun run = reefc("compile " + r.args);
    EXPECT_EQ(run.code, 2) << r.args;
    EXPECT_NE(run.err.find(r.message), std::string::npos) << run.err;
  }
  EXPECT_FALSE(fs::exists(f / "x.glb"));
}

// --- The timeline's page in headless Chromium ---

struct BrowserRun {
  int code = -1;
  std::string out;
};

BrowserRun chromium(const fs::path& page, const std::string& fragment, const std::string& mode) {
  static int runs = 0;
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(runs++);
  const fs::path profile = fs::temp_directory_path() / ("reef_writers_chromium_" + tag);
  const std::string cmd = std::string("timeout 300 ") + REEF_CHROMIUM +
                          " --headless --no-sandbox --disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader"
                          " --no-first-run --disable-background-networking --disable-component-update --disable-sync"
                          " '--host-resolver-rules=MAP * ~NOTFOUND' --user-data-dir=" + profile.string() +
                          " --virtual-time-budget=10000 --window-size=800,600 " + mode + " 'file://" +
                          fs::absolute(page).string() + fragment + "'";
  const test::ReefcRun r = test::run_command(cmd);
  fs::remove_all(profile);
  return {r.code, r.out};
}

std::string attribute(const std::string& dom, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(dom, m, std::regex(name + R"re(="([^"]*)")re"))) return "(none)";
  return m[1].str();
}

std::vector<unsigned char> screenshot(const fs::path& page, const std::string& fragment) {
  const fs::path png = fs::temp_directory_path() / ("reef_writers_shot_" + std::to_string(::getpid()) + ".png");
  fs::remove(png);
  chromium(page, fragment, "--screenshot=" + png.string());
  int w = 0, h = 0, channels = 0;
  unsigned char* rgb = stbi_load(png.string().c_str(), &w, &h, &channels, 3);
  fs::remove(png);
  if (!rgb) return {};
  std::vector<unsigned char> out(rgb, rgb + std::size_t(w) * std::size_t(h) * 3);
  stbi_image_free(rgb);
  return out;
}

// The timeline's page plays it: it reports the whole clip's duration (the .glb's last
// animation's last key time) and shows a different picture at two times.
TEST(Writers, TimelinePagePlaysTheAnimation) {
  if (std::string(REEF_CHROMIUM).empty() || !fs::exists(REEF_CHROMIUM)) GTEST_SKIP() << "Chromium not found";
  const Folder f("page");
  const std::string timeline = write(f / "grow.yaml", kTimeline);
  ASSERT_EQ(reefc("compile " + timeline + " -q -o " + f / "grow.html").code, 0);
  const json gltf = glb_json(embedded_glb(read_text(f / "grow.html")));
  const json& whole = gltf["animations"].back();
  const double duration = gltf["accessors"][whole["samplers"][0]["input"].get<int>()]["max"][0].get<double>();
  ASSERT_GT(duration, 0.5);

  const BrowserRun dom = chromium(f / "grow.html", "#t=0", "--dump-dom");
  ASSERT_EQ(dom.code, 0);
  EXPECT_EQ(attribute(dom.out, "data-reef-state"), "loaded");
  EXPECT_NEAR(std::stod(attribute(dom.out, "data-reef-duration")), duration, 1e-3);
  EXPECT_NE(dom.out.find("type=\"range\""), std::string::npos);

  const std::vector<unsigned char> start = screenshot(f / "grow.html", "#t=0");
  const std::vector<unsigned char> end = screenshot(f / "grow.html", "#t=" + std::to_string(duration));
  ASSERT_EQ(start.size(), 800u * 600u * 3u);
  ASSERT_EQ(end.size(), start.size());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < start.size(); i += 3) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(start[i + std::size_t(k)]) - int(end[i + std::size_t(k)])));
    changed += d > 24;
  }
  EXPECT_GT(changed, 800u * 600u / 100) << "the two times look the same";
  // A static page has no time slider of its own to show.
  const std::string spec = write(f / "star.yaml", kStatic);
  ASSERT_EQ(reefc("compile " + spec + " -q -o " + f / "star.html").code, 0);
  EXPECT_EQ(attribute(chromium(f / "star.html", "", "--dump-dom").out, "data-reef-duration"), "(none)");
}

}  // namespace
}  // namespace reef
