// reefc's SARIF 2.1.0 log: its rules, and each result at the right line and column. The
// schema itself is checked with ajv by the CLI tests (ctest spec.sarif_schema).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/source/sarif.hpp"
#include "support/helpers.hpp"

namespace reef::compiler {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path invalid_dir() { return fs::path(test::source_dir()) / "tests" / "specs" / "invalid"; }

json sarif_of(const std::vector<LoadedSpec>& specs) {
  std::vector<Diagnostic> all;
  SourceTexts sources;
  for (const LoadedSpec& s : specs) {
    all.insert(all.end(), s.diagnostics.list().begin(), s.diagnostics.list().end());
    if (!s.diagnostics.empty()) sources.emplace(s.diagnostics.list().front().file, s.source);
  }
  return json::parse(format_sarif(all, sources, kReefVersion));
}

TEST(Sarif, OneRunOfReefcWhoseRulesAreTheDiagnosticCodes) {
  const json log = sarif_of({});
  EXPECT_EQ(log["version"], "2.1.0");
  ASSERT_EQ(log["runs"].size(), 1u);
  const json& driver = log["runs"][0]["tool"]["driver"];
  EXPECT_EQ(driver["name"], "reefc");
  EXPECT_EQ(driver["version"], kReefVersion);
  std::vector<std::string> codes;
#define REEF_X(name, text) codes.push_back(text);
  REEF_DIAGNOSTIC_CODES(REEF_X)
#undef REEF_X
  ASSERT_EQ(driver["rules"].size(), codes.size());
  for (std::size_t i = 0; i < codes.size(); ++i) {
    EXPECT_EQ(driver["rules"][i]["id"], codes[i]);
    // Every code says what it means: a code added without a description fails here.
    ASSERT_TRUE(driver["rules"][i].contains("shortDescription")) << codes[i];
    EXPECT_FALSE(driver["rules"][i]["shortDescription"]["text"].get<std::string>().empty()) << codes[i];
  }
  EXPECT_TRUE(log["runs"][0]["results"].empty());
}

// Each invalid spec's first result is where expected.json pins its first diagnostic, and
// every result carries its diagnostic's rule, level, message, line, column and pointer.
TEST(Sarif, EveryResultAtItsDiagnosticsLineAndColumn) {
  std::ifstream in(invalid_dir() / "expected.json");
  const json expected = json::parse(in);
  std::vector<LoadedSpec> specs;
  std::vector<std::string> names;
  for (auto it = expected["specs"].begin(); it != expected["specs"].end(); ++it) {
    names.push_back(it.key());
    specs.push_back(load_spec((invalid_dir() / it.key()).string()));
    specs.back().diagnostics.sort();
  }
  const json log = sarif_of(specs);
  const json& results = log["runs"][0]["results"];
  const json& rules = log["runs"][0]["tool"]["driver"]["rules"];
  std::size_t r = 0;
  for (std::size_t s = 0; s < specs.size(); ++s) {
    const json& pin = expected["specs"][names[s]];
    for (std::size_t k = 0; k < specs[s].diagnostics.list().size(); ++k, ++r) {
      ASSERT_LT(r, results.size());
      const Diagnostic& d = specs[s].diagnostics.list()[k];
      const json& res = results[r];
      const json& loc = res["locations"][0]["physicalLocation"];
      EXPECT_EQ(res["ruleId"], std::string(code_text(d.code))) << names[s];
      EXPECT_EQ(rules[res["ruleIndex"].get<std::size_t>()]["id"], res["ruleId"]) << names[s];
      EXPECT_EQ(res["level"], "error") << names[s];
      EXPECT_EQ(res["properties"]["pointer"], d.pointer) << names[s];
      EXPECT_EQ(res["message"]["text"], d.message + (d.hint.empty() ? "" : " (" + d.hint + ")")) << names[s];
      EXPECT_EQ(loc["artifactLocation"]["uri"], sarif_uri((invalid_dir() / names[s]).string())) << names[s];
      ASSERT_TRUE(loc.contains("region")) << names[s];
      // The invalid specs are ASCII: code point columns are the byte columns.
      EXPECT_EQ(loc["region"]["startLine"], d.position.line) << names[s];
      EXPECT_EQ(loc["region"]["startColumn"], d.position.column) << names[s];
      if (k == 0) {
        EXPECT_EQ(res["ruleId"], pin["code"]) << names[s];
        EXPECT_EQ(loc["region"]["startLine"], pin["line"]) << names[s];
        EXPECT_EQ(loc["region"]["startColumn"], pin["column"]) << names[s];
      }
    }
  }
  EXPECT_EQ(r, results.size());
  EXPECT_GE(specs.size(), 45u);
}

TEST(Sarif, ColumnsCountCodePointsAndTheSpanEndsPastTheToken) {
  // The key "Ã©" is two bytes: the reader's byte column 34 of radius's value is code point 33.
  const std::string text = "version: 1\nscene:\n  - {kind: point, \xc3\xa9: 1, radius: -1}\n";
  LoadedSpec loaded = load_spec_text(text, "u.yaml");
  loaded.diagnostics.sort();
  const json log = sarif_of({loaded});
  EXPECT_EQ(log["runs"][0]["columnKind"], "unicodeCodePoints");
  std::size_t found = 0;
  for (std::size_t i = 0; i < loaded.diagnostics.list().size(); ++i) {
    const Diagnostic& d = loaded.diagnostics.list()[i];
    if (d.code != DiagnosticCode::out_of_range) continue;
    ++found;
    ASSERT_EQ(d.position.line, 3);
    ASSERT_EQ(d.position.column, 34);
    const json& region = log["runs"][0]["results"][i]["locations"][0]["physicalLocation"]["region"];
    EXPECT_EQ(region["startLine"], 3);
    EXPECT_EQ(region["startColumn"], 33);
    EXPECT_EQ(region["endColumn"], 35);  // past "-1": SARIF's end is exclusive
  }
  EXPECT_EQ(found, 1u);
}

TEST(Sarif, NoPositionNoRegion) {
  LoadedSpec missing = load_spec("/nonexistent/reef spec.yaml");
  const json log = sarif_of({missing});
  const json& res = log["runs"][0]["results"][0];
  EXPECT_EQ(res["ruleId"], "io-error");
  EXPECT_FALSE(res["locations"][0]["physicalLocation"].contains("region"));
  EXPECT_EQ(res["locations"][0]["physicalLocation"]["artifactLocation"]["uri"], "file:///nonexistent/reef%20spec.yaml");
}

TEST(Sarif, UrisArePercentEncodedAndAbsolutePathsAreFileUris) {
  EXPECT_EQ(sarif_uri("examples/tide_pool.yaml"), "examples/tide_pool.yaml");
  EXPECT_EQ(sarif_uri("my specs/a#1.yaml"), "my%20specs/a%231.yaml");
  EXPECT_EQ(sarif_uri("/work/x.yaml"), "file:///work/x.yaml");
  EXPECT_EQ(sarif_uri("\xc3\xa9.yaml"), "%C3%A9.yaml");
}

}  // namespace
}  // namespace reef::compiler
