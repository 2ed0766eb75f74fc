// .pre-commit-hooks.yaml, as pre-commit reads it and as its entry then runs.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "support/helpers.hpp"
#include "support/run_reefc.hpp"

namespace reef {
namespace {

namespace fs = std::filesystem;

YAML::Node hook() {
  const YAML::Node hooks = YAML::LoadFile((fs::path(test::source_dir()) / ".pre-commit-hooks.yaml").string());
  EXPECT_TRUE(hooks.IsSequence());
  for (const YAML::Node& h : hooks)
    if (h["id"] && h["id"].as<std::string>() == "reefc-validate") return h;
  ADD_FAILURE() << "no hook with id reefc-validate";
  return YAML::Node();
}

TEST(PreCommitHook, NamesReefcValidate) {
  const YAML::Node h = hook();
  ASSERT_TRUE(h.IsMap());
  // What pre-commit requires of every hook.
  for (const char* key : {"id", "name", "entry", "language"}) EXPECT_TRUE(h[key] && h[key].IsScalar()) << key;
  EXPECT_EQ(h["entry"].as<std::string>(), "reefc validate");
  const std::string language = h["language"].as<std::string>();
  EXPECT_TRUE(language == "system" || language == "script") << language;
}

TEST(PreCommitHook, FilesMatchSpecsOnly) {
  const YAML::Node h = hook();
  ASSERT_TRUE(h["files"]);
  // pre-commit uses Python's re.search; this pattern means the same in ECMAScript.
  const std::regex files(h["files"].as<std::string>());
  for (const char* yes : {"anemone.reef.yaml", "specs/star.reef.yml", "a/b/pool.reef.json"})
    EXPECT_TRUE(std::regex_search(yes, files)) << yes;
  for (const char* no : {"anemone.yaml", "star.reef.yaml.orig", "reef.json", "pool.reef.jsonc"})
    EXPECT_FALSE(std::regex_search(no, files)) << no;
}

TEST(PreCommitHook, ItsEntryChecksTheFilesItIsGiven) {
  // pre-commit appends the staged files to the entry: run it that way on a valid and an invalid spec.
  const YAML::Node h = hook();
  std::string entry = h["entry"].as<std::string>();
  ASSERT_EQ(entry.rfind("reefc ", 0), 0u);
  const std::string args = entry.substr(std::string("reefc ").size());
  const fs::path dir = fs::temp_directory_path() / ("reef_hook_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "good.reef.yaml") << "version: 1\nscene:\n  - {kind: point, name: ball, radius: 1}\n";
  std::ofstream(dir / "bad.reef.yaml") << "version: 1\nscene:\n  - {kind: point, name: ball, radus: 1}\n";
  const test::ReefcRun good = test::run_reefc(args + " " + (dir / "good.reef.yaml").string());
  EXPECT_EQ(good.code, 0) << good.out << good.err;
  const test::ReefcRun both =
      test::run_reefc(args + " " + (dir / "good.reef.yaml").string() + " " + (dir / "bad.reef.yaml").string());
  EXPECT_EQ(both.code, 1);
  EXPECT_NE(both.out.find("bad.reef.yaml:3:"), std::string::npos) << both.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reef
