// The invalid specs of tests/specs/invalid/: realistic mistakes, each with its first
// diagnostic (after sorting) pinned in expected.json. Also: a generated file over the size
// limit, and ajv as a second, independent judge of the schema (ctest spec.ajv_agreement).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "reef/compiler/compile.hpp"
#include "support/helpers.hpp"
#include "support/read_text.hpp"

namespace reef::compiler {
namespace {

using test::read_text;

namespace fs = std::filesystem;
using nlohmann::json;

fs::path invalid_dir() { return fs::path(test::source_dir()) / "tests" / "specs" / "invalid"; }

// expected.json, or null when it cannot be read (ExpectedJsonIsReadable then fails).
const json& expected() {
  static const json doc = [] {
    std::ifstream in(invalid_dir() / "expected.json");
    json j = json::parse(in, nullptr, false);
    return j.is_discarded() || !j.contains("specs") || !j["specs"].is_object() ? json() : j;
  }();
  return doc;
}

std::vector<std::string> pinned_files() {
  std::vector<std::string> out;
  if (!expected().is_null())
    for (auto it = expected()["specs"].begin(); it != expected()["specs"].end(); ++it) out.push_back(it.key());
  return out;
}

std::string describe(const Diagnostic& d) {
  return d.file + ":" + std::to_string(d.position.line) + ":" + std::to_string(d.position.column) + ": " +
         std::string(code_text(d.code)) + ": " + d.pointer + ": " + d.message + (d.hint.empty() ? "" : " (" + d.hint + ")");
}

std::string describe_all(const Diagnostics& ds) {
  std::string out;
  for (const Diagnostic& d : ds.list()) out += "\n  " + describe(d);
  return out;
}

TEST(InvalidSpecs, ExpectedJsonIsReadable) {
  ASSERT_FALSE(expected().is_null()) << "cannot parse " << (invalid_dir() / "expected.json");
  EXPECT_GE(expected()["specs"].size(), 45u);
  for (auto it = expected()["specs"].begin(); it != expected()["specs"].end(); ++it) {
    const json& e = it.value();
    for (const char* key : {"what", "code", "line", "column", "schema"}) EXPECT_TRUE(e.contains(key)) << it.key() << ": " << key;
  }
}

// No spec in the directory goes unpinned, and no pin names a missing spec.
TEST(InvalidSpecs, EveryFileIsPinned) {
  ASSERT_FALSE(expected().is_null());
  std::set<std::string> on_disk;
  for (const fs::directory_entry& e : fs::directory_iterator(invalid_dir()))
    if (e.is_regular_file() && e.path().filename() != "expected.json") on_disk.insert(e.path().filename().string());
  const std::vector<std::string> pinned = pinned_files();
  const std::set<std::string> pinned_set(pinned.begin(), pinned.end());
  for (const std::string& f : on_disk) EXPECT_TRUE(pinned_set.count(f)) << f << " has no entry in expected.json";
  for (const std::string& f : pinned_set) EXPECT_TRUE(on_disk.count(f)) << "expected.json names " << f << ", which does not exist";
  EXPECT_GE(on_disk.size(), 45u);
}

class PinnedSpec : public ::testing::TestWithParam<std::string> {};

TEST_P(PinnedSpec, FirstDiagnosticIsPinned) {
  const std::string name = GetParam();
  const json& e = expected().at("specs").at(name);
  const fs::path path = invalid_dir() / name;
  const std::string text = read_text(path);

  // Small, and saying what is wrong: a '# ' comment first (JSON has no comments, so its
  // description lives only in expected.json).
  EXPECT_LT(text.size(), 64u * 1024u) << name;
  EXPECT_FALSE(e.at("what").get<std::string>().empty()) << name;
  if (path.extension() == ".yaml" && !text.empty()) {
    EXPECT_EQ(text.rfind("# ", 0), 0u) << name << " does not start with '# '";
  }

  LoadedSpec loaded = load_spec(path.string());
  loaded.diagnostics.sort();
  const std::string all = describe_all(loaded.diagnostics);
  EXPECT_FALSE(loaded.spec) << name << " is valid";
  EXPECT_FALSE(loaded.io_failed) << name;
  EXPECT_TRUE(loaded.diagnostics.has_errors()) << name;
  ASSERT_FALSE(loaded.diagnostics.empty()) << name;

  const Diagnostic& first = loaded.diagnostics.list().front();
  EXPECT_EQ(code_text(first.code), e.at("code").get<std::string>()) << name << all;
  EXPECT_EQ(first.position.line, e.at("line").get<int>()) << name << all;
  EXPECT_EQ(first.position.column, e.at("column").get<int>()) << name << all;
  EXPECT_EQ(first.severity, Severity::error) << name << all;
  if (e.contains("hint")) {
    EXPECT_EQ(first.hint, e.at("hint").get<std::string>()) << name << all;
  }
  if (e.contains("also"))
    for (const json& a : e.at("also")) {
      bool found = false;
      for (const Diagnostic& d : loaded.diagnostics.list())
        found = found || (code_text(d.code) == a.at("code").get<std::string>() && d.position.line == a.at("line").get<int>() &&
                          d.position.column == a.at("column").get<int>() &&
                          (!a.contains("hint") || d.hint == a.at("hint").get<std::string>()));
      EXPECT_TRUE(found) << name << ": no " << a.dump() << all;
    }
  // Every position lies in the file: never past its last line.
  int lines = 0;
  for (std::size_t i = 0; i < text.size(); ++i) lines += text[i] == '\n' && i + 1 < text.size() ? 1 : 0;
  if (!text.empty()) ++lines;
  for (const Diagnostic& d : loaded.diagnostics.list()) {
    EXPECT_FALSE(d.message.empty()) << describe(d);
    EXPECT_EQ(d.file, path.string()) << describe(d);
    EXPECT_LE(d.position.line, std::max(lines, 1)) << describe(d);
  }
}

std::string param_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string out = info.param;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return out;
}

INSTANTIATE_TEST_SUITE_P(InvalidSpecs, PinnedSpec, ::testing::ValuesIn(pinned_files()), param_name);

// A file over the size limit is refused before parsing. Generated here: 4 MiB does not
// belong in the repository.
TEST(InvalidSpecs, FileOverTheSizeLimitIsRefused) {
  const std::size_t limit = ReaderLimits{}.max_bytes;
  const fs::path path = fs::temp_directory_path() / ("reef_too_large_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream out(path, std::ios::binary);
    std::string text = "# too large: a scene over the 4 MiB limit\nversion: 1\nscene:\n";
    for (std::size_t i = 0; text.size() <= limit + 1024; ++i)
      text += "  - {kind: point, name: p" + std::to_string(i) + ", radius: 0.5, centre: [" + std::to_string(i) + ", 0, 0]}\n";
    out << text;
  }
  ASSERT_GT(fs::file_size(path), limit);
  LoadedSpec loaded = load_spec(path.string());
  loaded.diagnostics.sort();
  fs::remove(path);
  EXPECT_FALSE(loaded.spec);
  EXPECT_FALSE(loaded.io_failed);
  ASSERT_TRUE(loaded.diagnostics.has_errors());
  EXPECT_EQ(loaded.diagnostics.list().front().code, DiagnosticCode::file_too_large) << describe_all(loaded.diagnostics);
  for (const Diagnostic& d : loaded.diagnostics.list()) {
    EXPECT_FALSE(d.message.empty()) << describe(d);
    EXPECT_EQ(d.file, path.string()) << describe(d);
  }
}

// ajv, a second validator of the same schema. ctest passes node in REEF_NODE (to every
// test); run directly without it, the test skips.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

TEST(AjvAgreement, AcceptsExamplesRejectsSchemaErrors) {
  const char* node = std::getenv("REEF_NODE");
  if (node == nullptr || *node == '\0') GTEST_SKIP() << "set REEF_NODE to node (ctest sets it on every test)";
  ASSERT_FALSE(expected().is_null());
  const fs::path source = test::source_dir();

  std::vector<std::string> examples;
  for (const fs::directory_entry& e : fs::directory_iterator(source / "examples"))
    if (e.path().extension() == ".yaml" || e.path().extension() == ".json") examples.push_back(e.path().string());
  ASSERT_FALSE(examples.empty());
  std::vector<std::string> files = examples;
  for (const std::string& f : pinned_files()) files.push_back((invalid_dir() / f).string());

  std::string cmd = shell_quote(node) + " " + shell_quote((source / "tests" / "tools" / "ajv_check.mjs").string()) + " " +
                    shell_quote((source / "schema" / "reef.schema.json").string());
  for (const std::string& f : files) cmd += " " + shell_quote(f);
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0;) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd << "\n" << out;

  std::map<std::string, json> ajv;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    const json j = json::parse(line, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << "not JSON: " << line;
    ajv[j["file"].get<std::string>()] = j;
  }
  ASSERT_EQ(ajv.size(), files.size()) << out;

  for (const std::string& f : examples) {
    const json& a = ajv.at(f);
    EXPECT_TRUE(a.at("parsed").get<bool>() && a.at("valid").get<bool>()) << f << " is invalid for ajv: " << a.dump();
    LoadedSpec loaded = load_spec(f);
    EXPECT_TRUE(loaded.spec) << f << " is invalid for reefc:" << describe_all(loaded.diagnostics);
  }
  for (const std::string& name : pinned_files()) {
    if (!expected().at("specs").at(name).at("schema").get<bool>()) continue;  // syntax, aliases, NaN, semantics: not ajv's to judge
    const json& a = ajv.at((invalid_dir() / name).string());
    EXPECT_TRUE(a.at("parsed").get<bool>()) << name << " does not parse for the yaml package: " << a.dump();
    EXPECT_FALSE(a.at("valid").get<bool>()) << name << " is marked schema-invalid, but ajv accepts it";
  }
}

}  // namespace
}  // namespace reef::compiler
