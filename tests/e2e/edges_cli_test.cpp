// reefc at the edges of its input and output, as a hostile file or an unlucky CI job meets
// it: reads bounded while the bytes arrive, I/O errors with the system's reason, strict
// JSON for .json specs, no raw escape sequence from a spec or a file name on a terminal,
// stdin as "-", and the conventions of a command-line tool (did-you-mean, TERM=dumb,
// real warnings, goldens in new folders).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "reef/compiler/source/reader.hpp"
#include "support/helpers.hpp"
#include "support/run_reefc.hpp"
#include "support/terminal.hpp"

namespace reef {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratch(const std::string& name) {
  // ctest runs tests in parallel processes: names carry the pid.
  return fs::temp_directory_path() / ("reef_edges_" + std::to_string(::getpid()) + "_" + name);
}

std::string write_spec(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

test::ReefcRun reefc(const std::string& args) { return test::run_command("env -u NO_COLOR CI=true " + std::string(REEF_REEFC) + " " + args); }

const std::string kValid = "version: 1\nscene:\n  - kind: point\n    name: ball\n    radius: 1\n";

// --- Reads ---------------------------------------------------------------------------

struct Piped {
  int code = -1;
  long peak_kib = 0;  // the child's peak resident set
  std::string out;
  double seconds = 0;
};

// reefc with `bytes` zero bytes written into its stdin through a pipe (until it stops
// reading), stdout captured; its exit code and peak memory from wait4.
Piped pipe_zeros_into(const std::vector<std::string>& args, std::size_t bytes) {
  int in[2], out[2];
  if (::pipe(in) != 0 || ::pipe(out) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::alarm(60);  // a watchdog: a reefc that reads forever dies of SIGALRM, and the test fails
    ::dup2(in[0], STDIN_FILENO);
    ::dup2(out[1], STDOUT_FILENO);
    ::close(in[0]), ::close(in[1]), ::close(out[0]), ::close(out[1]);
    ::setenv("CI", "true", 1);
    std::vector<char*> argv{const_cast<char*>(REEF_REEFC)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(REEF_REEFC, argv.data());
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  const auto start = std::chrono::steady_clock::now();
  ::signal(SIGPIPE, SIG_IGN);  // reefc closes its end early: the write fails with EPIPE
  const std::vector<char> block(1 << 20, '\0');
  for (std::size_t sent = 0; sent < bytes;) {
    const ssize_t n = ::write(in[1], block.data(), std::min(block.size(), bytes - sent));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    sent += static_cast<std::size_t>(n);
  }
  ::close(in[1]);
  Piped p;
  std::array<char, 4096> buf{};
  for (ssize_t n; (n = ::read(out[0], buf.data(), buf.size())) > 0;) p.out.append(buf.data(), static_cast<std::size_t>(n));
  ::close(out[0]);
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  p.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  p.peak_kib = usage.ru_maxrss;
  return p;
}

TEST(Edges, APipeOf200MBIsRefusedAtTheLimitWithoutReadingIt) {
  const Piped p = pipe_zeros_into({"validate", "-"}, 200u << 20);
  EXPECT_EQ(p.code, 1) << p.out;
  EXPECT_NE(p.out.find("<stdin>: error: the file has more than 4194304 bytes, over the limit of 4194304"), std::string::npos)
      << p.out;
  EXPECT_NE(p.out.find("[file-too-large]"), std::string::npos) << p.out;
  // Read whole, 200 MB would need over 200 MB of memory; bounded, reefc stays far below:
  // within 64 MiB of what a 1 KiB pipe costs (a sanitizer's shadow memory is in both), and
  // under 100 MiB outright where no sanitizer adds its own.
  const Piped small = pipe_zeros_into({"validate", "-"}, 1u << 10);
  EXPECT_LT(p.peak_kib, small.peak_kib + 64 * 1024) << "peak RSS " << p.peak_kib << " KiB, " << small.peak_kib << " for 1 KiB";
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  EXPECT_LT(p.peak_kib, 100 * 1024) << "peak RSS " << p.peak_kib << " KiB";
#endif
  std::cout << "[ measured ] 200 MB pipe: refused in " << p.seconds << " s, peak RSS " << p.peak_kib << " KiB\n";
}

TEST(Edges, DevicesFoldersAndMissingFilesAreIOErrorsWithTheSystemsReason) {
  const test::ReefcRun zero = reefc("validate /dev/zero");
  EXPECT_EQ(zero.code, 2);
  EXPECT_EQ(zero.out, "/dev/zero: error: cannot read the file: a character device, not a file [io-error]\n");
  const fs::path dir = scratch("a_folder.yaml");
  fs::create_directories(dir);
  const test::ReefcRun folder = reefc("validate " + dir.string());
  EXPECT_EQ(folder.code, 2);
  EXPECT_EQ(folder.out, dir.string() + ": error: cannot read the file: Is a directory [io-error]\n");
  fs::remove(dir);
  const test::ReefcRun missing = reefc("validate /nonexistent/spec.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.out, "/nonexistent/spec.yaml: error: cannot read the file: No such file or directory [io-error]\n");
  // A file whose read fails part way: reefc's own memory file reads nothing at offset 0.
  const test::ReefcRun mem = reefc("validate /proc/self/mem");
  EXPECT_EQ(mem.code, 2);
  EXPECT_NE(mem.out.find("/proc/self/mem: error: cannot read the file: Input/output error [io-error]"), std::string::npos)
      << mem.out;
  // compile and tree say the same, on stderr, with exit code 2 and no output file.
  const fs::path glb = scratch("never.glb");
  const test::ReefcRun compile = reefc("compile /dev/zero -o " + glb.string());
  EXPECT_EQ(compile.code, 2);
  EXPECT_NE(compile.err.find("/dev/zero: error: cannot read the file: a character device, not a file [io-error]"),
            std::string::npos)
      << compile.err;
  EXPECT_FALSE(fs::exists(glb));
  EXPECT_EQ(reefc("tree /nonexistent/spec.yaml").code, 2);
}

TEST(Edges, JsonFormatLeavesOutTheLineAndColumnOfAnIOError) {
  const test::ReefcRun missing = reefc("validate --format json /nonexistent/spec.yaml");
  EXPECT_EQ(missing.code, 2);
  const json d = json::parse(missing.out);
  EXPECT_FALSE(d.contains("line")) << missing.out;
  EXPECT_FALSE(d.contains("column")) << missing.out;
  EXPECT_EQ(d["code"], "io-error");
  EXPECT_EQ(d["message"], "cannot read the file: No such file or directory");
}

TEST(Edges, DashReadsTheSpecFromStdinInEveryCommand) {
  const std::string spec = write_spec("ok.yaml", kValid);
  const std::string bad = write_spec("bad.yaml", "version: 1\nscene:\n  - kind: point\n    radus: 1\n");
  EXPECT_EQ(reefc("validate - < " + spec).code, 0);
  const test::ReefcRun invalid = reefc("validate - < " + bad);
  EXPECT_EQ(invalid.code, 1);
  EXPECT_NE(invalid.out.find("<stdin>:4:5: error: /scene/0/radus: unknown key 'radus'"), std::string::npos) << invalid.out;
  EXPECT_NE(invalid.out.find("  4 |     radus: 1\n"), std::string::npos) << invalid.out;  // the excerpt from stdin's text
  // SARIF names stdin as the other formats do, with code point columns from its text.
  const std::string wide = write_spec("wide.yaml", "version: 1\nscene:\n  - {kind: point, \xc3\xa9t\xc3\xa9: 1, radius: -1}\n");
  const json log = json::parse(reefc("validate --format sarif - < " + wide).out);
  bool found = false;
  for (const json& r : log["runs"][0]["results"]) {
    if (r["ruleId"] != "out-of-range") continue;
    found = true;
    EXPECT_EQ(r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"], "%3Cstdin%3E");
    EXPECT_EQ(r["locations"][0]["physicalLocation"]["region"]["startColumn"], 35);
  }
  EXPECT_TRUE(found);
  const test::ReefcRun tree = reefc("tree - < " + spec);
  EXPECT_EQ(tree.code, 0);
  EXPECT_EQ(tree.out, reefc("tree " + spec).out);
  // A timeline is read twice (is it one? then its frames): stdin is read once and kept.
  const std::string timeline = test::source_dir() + "/examples/escape_response.yaml";
  const test::ReefcRun frame = reefc("tree - --frame 3 < " + timeline);
  EXPECT_EQ(frame.code, 0) << frame.err;
  EXPECT_EQ(frame.out, reefc("tree " + timeline + " --frame 3").out);
  const fs::path glb = scratch("stdin.glb");
  const test::ReefcRun compile = reefc("compile - --quiet --quality draft -o " + glb.string() + " < " + spec);
  EXPECT_EQ(compile.code, 0) << compile.err;
  EXPECT_TRUE(fs::exists(glb));
  fs::remove(glb);
}

// --- Strict JSON -----------------------------------------------------------------------

struct JsonCase {
  const char* name;
  const char* text;
  const char* where;    // file:LINE:COL
  const char* message;  // a part of the message
};

TEST(Edges, JsonSpecsAreStrictJsonWithThePositionOfTheFirstOffence) {
  const JsonCase cases[] = {
      {"trailing_comma.json", "{\n  \"version\": 1,\n  \"scene\": [{\"kind\": \"point\", \"radius\": 1},]\n}\n", ":3:43:",
       "found a comma after the last item of an array: JSON allows none before ']'"},
      {"comment.json", "{\n  \"version\": 1,  # the format\n  \"scene\": [{\"kind\": \"point\", \"radius\": 1}]\n}\n",
       ":2:18:", "found a comment: JSON has no comments"},
      {"single_quotes.json", "{\n  \"version\": 1,\n  'scene': [{\"kind\": \"point\", \"radius\": 1}]\n}\n", ":3:3:",
       "found ''scene'', a single-quoted string: JSON strings take double quotes"},
      {"bare_word.json", "{\n  \"version\": 1,\n  \"scene\": [{\"kind\": point, \"radius\": 1}]\n}\n", ":3:22:",
       "found 'point', which JSON cannot read: expected a string in double quotes"},
      {"bare_key.json", "{\n  version: 1,\n  \"scene\": [{\"kind\": \"point\", \"radius\": 1}]\n}\n", ":2:3:",
       "found 'version', which JSON cannot read"},
  };
  for (const JsonCase& c : cases) {
    const std::string path = write_spec(c.name, c.text);
    const test::ReefcRun r = reefc("validate " + path);
    EXPECT_EQ(r.code, 1) << c.name << "\n" << r.out;
    EXPECT_NE(r.out.find(path + c.where + " error: "), std::string::npos) << c.name << "\n" << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.name << "\n" << r.out;
    EXPECT_NE(r.out.find("[syntax-error]"), std::string::npos) << c.name << "\n" << r.out;
    // The same text as YAML is read as before: YAML takes all of these.
    const std::string as_yaml = write_spec(std::string(c.name) + ".yaml", c.text);
    EXPECT_EQ(reefc("validate " + as_yaml).out.find("[syntax-error]"), std::string::npos) << c.name;
  }
  // Valid JSON keeps its positions for later diagnostics.
  const std::string ok = write_spec("range.json", "{\"version\": 1,\n \"scene\": [{\"kind\": \"point\", \"radius\": -1}]}\n");
  const test::ReefcRun range = reefc("validate " + ok);
  EXPECT_EQ(range.code, 1);
  EXPECT_NE(range.out.find(ok + ":2:40: error: /scene/0/radius: "), std::string::npos) << range.out;
  EXPECT_NE(range.out.find("[out-of-range]"), std::string::npos) << range.out;
}

// --- Clean terminals -------------------------------------------------------------------

bool raw_control(const std::string& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == 0x1b || c == 0x07) return true;
  }
  return false;
}

TEST(Edges, AnEscapeSequenceInAKeyNeverReachesTheTerminalRaw) {
  const std::string spec = write_spec("hostile.yaml", "version: 1\nscene:\n  - kind: point\n    \"" + std::string("radus\\e]0;PWNED\\a\\e[2J") + "\": 1\n    radius: 1\n");
  const fs::path glb = scratch("hostile.glb"), png = scratch("hostile.png");
  for (const std::string& cmd :
       {"validate " + spec, "validate --format json " + spec, "validate --format github " + spec,
        "validate --format sarif " + spec, "validate --color always " + spec, "compile " + spec + " -o " + glb.string(),
        "tree " + spec, "render " + spec + " -o " + png.string()}) {
    const test::ReefcRun r = reefc(cmd);
    EXPECT_EQ(r.code, 1) << cmd;
    const std::string both = r.out + r.err;
    EXPECT_NE(both.find("radus"), std::string::npos) << cmd << both;
    if (cmd.find("--color always") == std::string::npos) {
      EXPECT_FALSE(raw_control(both)) << cmd << "\n" << both;
    }
  }
  const test::ReefcRun text = reefc("validate --color never " + spec);
  EXPECT_NE(text.out.find("/scene/0/radus\\e]0;PWNED\\a\\e[2J: unknown key 'radus\\e]0;PWNED\\a\\e[2J'"), std::string::npos)
      << text.out;
  // Coloured, the only escapes are reefc's own colours: none opens an OSC or clears the screen.
  const test::ReefcRun coloured = reefc("validate --color always " + spec);
  EXPECT_EQ(coloured.out.find("\x1b]"), std::string::npos);
  EXPECT_EQ(coloured.out.find("\x1b[2J"), std::string::npos);
  EXPECT_EQ(coloured.out.find('\x07'), std::string::npos);
}

TEST(Edges, AFileNameIsPrintableAndEscapedAsAGithubProperty) {
  const fs::path dir = scratch("names");
  fs::create_directories(dir);
  const fs::path weird = dir / "we,ird:name\x1b[2J.yaml";
  std::ofstream(weird) << "version: 1\nscene:\n  - kind: point\n    radus: 1\n";
  const test::ReefcRun gh = reefc("validate --format github " + shell_quote(weird.string()));
  EXPECT_EQ(gh.code, 1);
  EXPECT_FALSE(raw_control(gh.out + gh.err)) << gh.out;
  EXPECT_NE(gh.out.find("::error file=" + dir.string() + "/we%2Cird%3Aname\\e[2J.yaml,line=4,col=5,title=unknown-key::"),
            std::string::npos)
      << gh.out;
  const test::ReefcRun text = reefc("validate " + shell_quote(weird.string()));
  EXPECT_FALSE(raw_control(text.out + text.err)) << text.out;
  EXPECT_NE(text.out.find("/we,ird:name\\e[2J.yaml:4:5: error:"), std::string::npos) << text.out;
  // An output path that cannot be written: its name in the message is printable too.
  const test::ReefcRun out = reefc("compile " + shell_quote(weird.string()) + " -o " + shell_quote("/nonexistent/\x1b[2J.glb"));
  EXPECT_FALSE(raw_control(out.out + out.err)) << out.err;
  fs::remove_all(dir);
}

TEST(Edges, GithubMessagesEscapePercentAndLineBreaks) {
  const std::string spec = write_spec("percent.yaml", "version: 1\nscene:\n  - kind: point\n    \"a%b\\nc\": 1\n    radius: 1\n");
  const test::ReefcRun gh = reefc("validate --format github " + spec);
  EXPECT_EQ(gh.code, 1);
  EXPECT_NE(gh.out.find("::/scene/0/a%25b\\nc: unknown key 'a%25b\\nc'"), std::string::npos) << gh.out;
  EXPECT_EQ(std::count(gh.out.begin(), gh.out.end(), '\n'), 1) << gh.out;  // one line: the key's line break is escaped
}

// --- Columns ---------------------------------------------------------------------------

TEST(Edges, EveryFormatCountsColumnsInCodePoints) {
  // "é" is two bytes: radius's value -1 starts at byte 37, code point 35.
  const std::string spec = write_spec("u.yaml", "version: 1\nscene:\n  - {kind: point, \xc3\xa9t\xc3\xa9: 1, radius: -1}\n");
  const test::ReefcRun text = reefc("validate " + spec);
  EXPECT_NE(text.out.find(spec + ":3:35: error: /scene/0/radius:"), std::string::npos) << text.out;
  const test::ReefcRun gh = reefc("validate --format github " + spec);
  EXPECT_NE(gh.out.find(",line=3,col=35,title=out-of-range"), std::string::npos) << gh.out;
  const test::ReefcRun js = reefc("validate --format json " + spec);
  bool found = false;
  std::istringstream lines(js.out);
  for (std::string line; std::getline(lines, line);) {
    const json d = json::parse(line);
    if (d["code"] != "out-of-range") continue;
    found = true;
    EXPECT_EQ(d["line"], 3);
    EXPECT_EQ(d["column"], 35);
  }
  EXPECT_TRUE(found) << js.out;
  const json sarif = json::parse(reefc("validate --format sarif " + spec).out);
  EXPECT_EQ(sarif["runs"][0]["columnKind"], "unicodeCodePoints");
  found = false;
  for (const json& r : sarif["runs"][0]["results"]) {
    if (r["ruleId"] != "out-of-range") continue;
    found = true;
    EXPECT_EQ(r["locations"][0]["physicalLocation"]["region"]["startColumn"], 35);
  }
  EXPECT_TRUE(found);
}

// --- Conventions -----------------------------------------------------------------------

TEST(Edges, AnUnknownCommandIsNamedWithTheClosestOne) {
  const test::ReefcRun r = reefc("valdate x.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "reefc: unknown command 'valdate' (did you mean 'validate'?); the commands are compile, validate, tree, render, "
            "schema, explain, lsp, merge and watch (reefc --help)\n");
  const test::ReefcRun far = reefc("bogus");
  EXPECT_EQ(far.code, 2);
  EXPECT_NE(far.err.find("reefc: unknown command 'bogus'; the commands are"), std::string::npos) << far.err;
  const test::ReefcRun hostile = reefc(shell_quote("x\x1b[2J"));
  EXPECT_FALSE(raw_control(hostile.err)) << hostile.err;
}

TEST(Edges, ExplainPrintsACodesExplanation) {
  const test::ReefcRun r = reefc("explain unknown-key");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("unknown-key: A key the schema does not define.\n\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("misspelling"), std::string::npos);
  const test::ReefcRun all = reefc("explain");
  EXPECT_EQ(all.code, 0);
  EXPECT_NE(all.out.find("io-error: The file cannot be read.\n"), std::string::npos);
  const test::ReefcRun typo = reefc("explain unknown-kee");
  EXPECT_EQ(typo.code, 2);
  EXPECT_EQ(typo.err, "reefc explain: unknown code 'unknown-kee' (did you mean 'unknown-key'?); 'reefc explain' lists them\n");
}

// reefc on a pseudo-terminal with TERM set (NO_COLOR unset): what the terminal received.
std::string on_terminal(const std::vector<std::string>& args, const char* term) {
  return test::on_terminal(args, {{"NO_COLOR", nullptr}, {"TERM", term}});
}

TEST(Edges, TermDumbMeansNoColour) {
  const std::string spec = write_spec("bad.yaml", "version: 1\nscene:\n  - kind: point\n    radus: 1\n");
  const std::string xterm = on_terminal({"validate", spec}, "xterm-256color");
  EXPECT_NE(xterm.find("\x1b[1;31merror:"), std::string::npos) << xterm;
  const std::string dumb = on_terminal({"validate", spec}, "dumb");
  EXPECT_EQ(dumb.find('\x1b'), std::string::npos) << dumb;
  EXPECT_NE(dumb.find("error: /scene/0/radus"), std::string::npos) << dumb;
  // Asked for by name, colour still comes.
  EXPECT_NE(on_terminal({"validate", "--color", "always", spec}, "dumb").find("\x1b[1;31merror:"), std::string::npos);
}

TEST(Edges, WarningsAreRealAndWarningsAsErrorsFailsOnThem) {
  // A grid of one copy along y and z: the spacing along them moves nothing.
  const std::string grid = write_spec("grid.yaml",
                                      "version: 1\nscene:\n  - kind: grid\n    counts: [3, 1, 1]\n    spacing: [2, 5, 0]\n"
                                      "    child: {kind: point, radius: 0.5}\n");
  const test::ReefcRun r = reefc("validate " + grid);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, grid + ":5:18: warning: /scene/0/spacing/1: the spacing along y (5) has no effect: counts along y is 1 "
                          "(write 0 there, or more than one copy along y) [has-no-effect]\n"
                          "  5 |     spacing: [2, 5, 0]\n"
                          "    |                  ^\n");
  const test::ReefcRun strict = reefc("validate --warnings-as-errors " + grid);
  EXPECT_EQ(strict.code, 1);
  EXPECT_EQ(strict.out, r.out);
  // The same grid with spacing 0 where nothing moves: no warning, and the flag passes.
  const std::string quiet = write_spec("grid0.yaml",
                                       "version: 1\nscene:\n  - kind: grid\n    counts: [3, 1, 1]\n    spacing: [2, 0, 0]\n"
                                       "    child: {kind: point, radius: 0.5}\n");
  const test::ReefcRun clean = reefc("validate --warnings-as-errors " + quiet);
  EXPECT_EQ(clean.code, 0) << clean.out;
  EXPECT_EQ(clean.out, "");
  // One spacing written for every axis is not a value meant for the axes of one copy.
  const std::string uniform = write_spec("grid_uniform.yaml",
                                         "version: 1\nscene:\n  - kind: grid\n    counts: [3, 1, 1]\n    spacing: [2, 2, 2]\n"
                                         "    child: {kind: point, radius: 0.5}\n");
  EXPECT_EQ(reefc("validate --warnings-as-errors " + uniform).out, "");
  // An item whose box misses mesh.bounds: compiling it is certain to fail, and validate says so first.
  const std::string far = write_spec("far.yaml",
                                     "version: 1\nmesh:\n  bounds: {min: [-5, -5, -5], max: [5, 5, 5]}\nscene:\n"
                                     "  - kind: point\n    name: far\n    centre: [50, 0, 0]\n    radius: 1\n");
  const test::ReefcRun outside = reefc("validate " + far);
  EXPECT_EQ(outside.code, 0) << outside.out;
  EXPECT_NE(outside.out.find(far + ":5:5: warning: /scene/0: scene item 'far' lies wholly outside mesh.bounds"),
            std::string::npos)
      << outside.out;
  EXPECT_NE(outside.out.find("[outside-bounds]"), std::string::npos);
  EXPECT_EQ(reefc("validate --warnings-as-errors " + far).code, 1);
  const test::ReefcRun compile = reefc("compile --quiet " + far + " -o " + scratch("far.glb").string());
  EXPECT_EQ(compile.code, 1);  // as the warning said
  EXPECT_NE(compile.err.find("beyond the declared bounds"), std::string::npos) << compile.err;
  // Phyllotaxis: cycle_scale values past the listed cycles.
  const std::string phyllo = write_spec("phyllo.yaml",
                                        "version: 1\nscene:\n  - kind: phyllotaxis\n    profile: [[2, 0], [0, 2]]\n"
                                        "    size: 0.2\n    cycles: [5, 8]\n    cycle_scale: [1, 0.9, 0.8]\n"
                                        "    child: {kind: point, radius: 0.2}\n");
  const test::ReefcRun cs = reefc("validate " + phyllo);
  EXPECT_EQ(cs.code, 0) << cs.out;
  EXPECT_NE(cs.out.find(phyllo + ":7:27: warning: /scene/0/cycle_scale/2: cycle_scale has 3 values for 2 cycles"),
            std::string::npos)
      << cs.out;
  // No example warns.
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(test::source_dir()) / "examples")) {
    const test::ReefcRun ex = reefc("validate --warnings-as-errors " + e.path().string());
    EXPECT_EQ(ex.code, 0) << e.path() << ex.out;
  }
}

TEST(Edges, AMisspeltRequiredKeyIsOneError) {
  const std::string spec = write_spec("misspelt.yaml", "version: 1\nscene:\n  - kind: point\n    radus: 1\n");
  const test::ReefcRun r = reefc("validate --format json " + spec);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  const json d = json::parse(r.out);
  EXPECT_EQ(d["code"], "unknown-key");
  EXPECT_EQ(d["hint"], "did you mean 'radius'? 'radius' is required, and missing here");
  // A key that is simply absent is still missing-key.
  const std::string absent = write_spec("absent.yaml", "version: 1\nscene:\n  - kind: point\n    colour: \"#ffffff\"\n");
  EXPECT_NE(reefc("validate " + absent).out.find("missing the required key 'radius' [missing-key]"), std::string::npos);
}

// 250 unknown keys: the first 100 are shown, sorted by position, and one more counts the
// rest; --max-diagnostics 0 shows every one.
TEST(Edges, OneFileShowsAtMostAHundredDiagnosticsAndCountsTheRest) {
  std::string text = "version: 1\nscene:\n  - kind: point\n    radius: 1\n";
  for (int i = 0; i < 250; ++i) text += "    radus" + std::to_string(i) + ": 1\n";
  const std::string spec = write_spec("flood.yaml", text);
  const test::ReefcRun r = reefc("validate --format json " + spec);
  EXPECT_EQ(r.code, 1);
  std::vector<json> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) lines.push_back(json::parse(line));
  ASSERT_EQ(lines.size(), 101u);
  for (std::size_t k = 0; k < 100; ++k) {
    EXPECT_EQ(lines[k]["code"], "unknown-key") << k;
    EXPECT_EQ(lines[k]["line"], 5 + static_cast<int>(k)) << k;
  }
  const json& rest = lines[100];
  EXPECT_EQ(rest["code"], "too-many-diagnostics");
  EXPECT_EQ(rest["severity"], "error");
  EXPECT_EQ(rest["line"], 5 + 100);  // where the first one not shown is
  EXPECT_NE(rest["message"].get<std::string>().find("this and 149 more diagnostics after it are not shown"), std::string::npos)
      << rest.dump();
  const test::ReefcRun all = reefc("validate --format json --max-diagnostics 0 " + spec);
  EXPECT_EQ(std::count(all.out.begin(), all.out.end(), '\n'), 250);
  const test::ReefcRun three = reefc("validate --max-diagnostics 3 " + spec);
  EXPECT_NE(three.out.find("[too-many-diagnostics]"), std::string::npos) << three.out;
  // SARIF carries it as one more result, with its rule.
  const json log = json::parse(reefc("validate --format sarif " + spec).out);
  EXPECT_EQ(log["runs"][0]["results"].size(), 101u);
  EXPECT_EQ(reefc("validate --max-diagnostics x " + spec).code, 2);
  fs::remove(spec);
}

TEST(Edges, TheScattersOldKeyOnIsRefusedWithItsNewName) {
  const std::string spec = write_spec("on.yaml",
                                      "version: 1\nscene:\n  - kind: scatter\n    spacing: 0.5\n    on: {kind: point, radius: 2}\n"
                                      "    child: {kind: point, radius: 0.1}\n");
  const test::ReefcRun r = reefc("validate --format json " + spec);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;  // one error, not a second for the missing 'onto'
  const json d = json::parse(r.out);
  EXPECT_EQ(d["code"], "unknown-key");
  EXPECT_EQ(d["pointer"], "/scene/0/on");
  EXPECT_EQ(d["line"], 5);
  EXPECT_EQ(d["column"], 5);
  EXPECT_EQ(d["hint"], "did you mean 'onto'? The key 'on' was renamed 'onto': YAML 1.1 loaders such as PyYAML read on as "
                       "the boolean true");
  const std::string fixed = write_spec("onto.yaml",
                                       "version: 1\nscene:\n  - kind: scatter\n    spacing: 0.5\n    onto: {kind: point, radius: 2}\n"
                                       "    child: {kind: point, radius: 0.1}\n");
  EXPECT_EQ(reefc("validate " + fixed).code, 0);
  // The schema and its reference name the new key only.
  std::ifstream schema(test::source_dir() + "/schema/reef.schema.json");
  const json j = json::parse(schema);
  const std::string text = j.dump();
  EXPECT_NE(text.find("\"onto\""), std::string::npos);
  EXPECT_EQ(text.find("\"on\""), std::string::npos);
}

TEST(Edges, UpdateCreatesTheGoldensFolders) {
  const std::string spec = write_spec("golden.yaml", kValid);
  const fs::path root = scratch("goldens");
  const fs::path golden = root / "deep" / "er" / "ball.tree.json";
  const test::ReefcRun r = reefc("tree " + spec + " --check " + golden.string() + " --update");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "reefc: created " + golden.string() + "\n");
  EXPECT_EQ(reefc("tree " + spec + " --check " + golden.string()).code, 0);
  fs::remove_all(root);
}

TEST(Edges, ADiffAtTheDocumentRootSaysSo) {
  const std::string spec = write_spec("root.yaml", kValid);
  const fs::path golden = scratch("root.tree.json");
  std::ofstream(golden) << "[]\n";  // JSON, but not a tree: the root itself differs
  const test::ReefcRun r = reefc("tree " + spec + " --check " + golden.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE((r.out + r.err).find("the document root: "), std::string::npos) << r.out << r.err;
  EXPECT_EQ((r.out + r.err).find("\n: "), std::string::npos) << r.out << r.err;
  fs::remove(golden);
}

TEST(Edges, TimelineDiagnosticsCarryTheirExcerpt) {
  std::ifstream in(test::source_dir() + "/examples/escape_response.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string spec_text = text.str();
  const std::size_t at = spec_text.find("\ntimeline:\n");
  ASSERT_NE(at, std::string::npos);
  spec_text.insert(at + std::string("\ntimeline:\n").size(), "  fsp: 24\n");  // a misspelt key inside the timeline
  const std::string spec = write_spec("timeline.yaml", spec_text);
  for (const std::string& cmd : {"compile --quiet " + spec + " -o " + scratch("t.glb").string(),
                                 "render --quiet " + spec + " -o " + scratch("t.png").string(), "tree " + spec + " --frame 0"}) {
    const test::ReefcRun r = reefc(cmd);
    EXPECT_EQ(r.code, 1) << cmd << r.err;
    EXPECT_NE(r.err.find("/timeline/fsp: unknown key 'fsp'"), std::string::npos) << cmd << r.err;
    EXPECT_NE(r.err.find(" |   fsp: 24\n"), std::string::npos) << cmd << r.err;  // the excerpt
    EXPECT_NE(r.err.find(" |   ^~~\n"), std::string::npos) << cmd << r.err;
  }
}

// --- SARIF for GitHub code scanning ---------------------------------------------------

std::vector<std::string> all_specs() {
  std::vector<std::string> files;
  for (const char* dir : {"examples", "tests/specs/invalid"})
    for (const fs::directory_entry& e : fs::directory_iterator(fs::path(test::source_dir()) / dir))
      if ((e.path().extension() == ".yaml" || e.path().extension() == ".json") && e.path().filename() != "expected.json")
        files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// The multitool's findings on a log, as "LEVEL RULE: message" lines (a result without a
// level is a warning, as SARIF says).
std::vector<std::string> multitool_findings(const char* tool, const fs::path& log) {
  const fs::path out = scratch("multitool.sarif");
  fs::remove(out);
  const test::ReefcRun r = test::run_command(shell_quote(tool) + " validate --rule-kind 'Gh;Sarif' --level 'Error;Warning' -o " +
                                             shell_quote(out.string()) + " " + shell_quote(log.string()));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  std::vector<std::string> findings;
  std::ifstream in(out);
  const json report = json::parse(in, nullptr, false);
  EXPECT_FALSE(report.is_discarded()) << r.out;
  if (report.is_discarded()) return findings;
  for (const json& res : report["runs"][0]["results"])
    findings.push_back(res.value("level", "warning") + " " + res["ruleId"].get<std::string>() + ": " +
                       res["message"].value("text", res["message"].dump()));
  fs::remove(out);
  return findings;
}

TEST(SarifMultitool, ReefcsSarifPassesGithubsRules) {
  // tools/setup.sh --test installs it; configuring under CI=true fails without the npm tools.
  const char* env = std::getenv("REEF_SARIF_MULTITOOL");
  const std::string tool_path = env != nullptr && *env != '\0'
                                    ? std::string(env)
                                    : std::string(REEF_SOURCE_DIR) + "/tests/tools/node_modules/@microsoft/sarif-multitool-linux/Sarif.Multitool";
  ASSERT_TRUE(fs::exists(tool_path)) << tool_path << " not found: tools/setup.sh --test installs it";
  const char* tool = tool_path.c_str();
  std::string args;
  for (const std::string& f : all_specs()) args += " " + f;
  const fs::path all = scratch("all.sarif"), missing = scratch("missing.sarif");
  std::ofstream(all) << reefc("validate --format sarif" + args).out;
  std::ofstream(missing) << reefc("validate --format sarif /nonexistent/spec.yaml").out;
  // Every spec's log: no error and no warning by GitHub's rules or SARIF's.
  for (const std::string& f : multitool_findings(tool, all)) ADD_FAILURE() << f;
  // An unreadable file has no position, so its result has no region: SARIF2017 (a warning
  // asking for a region on every location) is the one finding, and it is right to differ.
  for (const std::string& f : multitool_findings(tool, missing))
    EXPECT_EQ(f.rfind("warning SARIF2017: ", 0), 0u) << f;
  // The check can fail: a rule without its fullDescription and help is GH2012, an error.
  json broken = json::parse(std::ifstream(all));
  json& rule = broken["runs"][0]["tool"]["driver"]["rules"][0];
  rule.erase("fullDescription");
  rule.erase("help");
  const fs::path bad = scratch("broken.sarif");
  std::ofstream(bad) << broken.dump();
  const std::vector<std::string> found = multitool_findings(tool, bad);
  EXPECT_TRUE(std::any_of(found.begin(), found.end(), [](const std::string& f) { return f.rfind("error GH2012: ", 0) == 0; }))
      << found.size();
  for (const fs::path& p : {all, missing, bad}) fs::remove(p);
}

// The explanations name the reader's limits: they must be the limits.
TEST(Edges, ExplanationsSayTheReadersOwnLimits) {
  const compiler::ReaderLimits limits;
  EXPECT_EQ(limits.max_bytes, 4u << 20);
  EXPECT_NE(reefc("explain file-too-large").out.find("(4 MiB)"), std::string::npos);
  EXPECT_NE(reefc("explain too-deep").out.find("at most " + std::to_string(limits.max_depth) + " levels"), std::string::npos);
  EXPECT_EQ(limits.max_alias_nodes, 100'000u);
  EXPECT_NE(reefc("explain alias-limit").out.find("100 000 in all"), std::string::npos);
  EXPECT_EQ(limits.max_diagnostics, 100u);
  EXPECT_NE(reefc("explain too-many-diagnostics").out.find("At most 100 diagnostics"), std::string::npos);
}

TEST(Edges, SarifRulesCarryTheExplanationsAndTheDriverItsHome) {
  const json log = json::parse(reefc("validate --format sarif " + write_spec("ok.yaml", kValid)).out);
  const json& driver = log["runs"][0]["tool"]["driver"];
  EXPECT_TRUE(driver["informationUri"].get<std::string>().rfind("https://", 0) == 0) << driver.dump();
  ASSERT_FALSE(driver["rules"].empty());
  for (const json& rule : driver["rules"]) {
    const std::string id = rule["id"];
    const test::ReefcRun explained = reefc("explain " + id);
    ASSERT_EQ(explained.code, 0) << id;
    const std::string full = rule["fullDescription"]["text"];
    EXPECT_GT(full.size(), 60u) << id;
    // The same text as `reefc explain` prints.
    EXPECT_NE(explained.out.find(full), std::string::npos) << id;
    EXPECT_NE(rule["help"]["text"].get<std::string>().find(full), std::string::npos) << id;
    EXPECT_NE(rule["help"]["markdown"].get<std::string>().find(full), std::string::npos) << id;
  }
}

}  // namespace
}  // namespace reef
