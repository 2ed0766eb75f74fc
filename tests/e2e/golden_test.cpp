// Golden tree dumps in tests/golden/, one per example and one for a timeline's middle
// frame, as reef-tree-lines (one node per line) compared by check_golden, the comparison
// `reefc tree --check` makes. REEF_UPDATE_GOLDEN=1 rewrites them (docs/cli.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/golden.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/dump/tree_lines.hpp"
#include "reef/compiler/timeline/frames.hpp"
#include "support/helpers.hpp"
#include "support/read_text.hpp"

namespace reef::compiler {
namespace {

using test::read_text;

namespace fs = std::filesystem;

const fs::path golden_dir() { return fs::path(test::source_dir()) / "tests" / "golden"; }

// A golden that pins only its difference from another, and why the other holds the rest.
struct Based {
  const char* stem;
  const char* base;
};
// tide_pool's anemone and star are escape_response's (same seed, same creatures): only
// their placement and the contact differ. The middle frame is escape_response moved.
constexpr Based kBased[] = {{"tide_pool", "escape_response.tree.jsonl"},
                            {"escape_response.frame_17", "escape_response.tree.jsonl"}};

// The reef bed's 300 distinct creatures dump to 16 MB of lines (reefc tree --format lines,
// 2026-12-21): too much to hold in the repository. Its determinism is checked here all the same, and its placement and
// streams by tests/compiler/bed_test.cpp on smaller beds.
bool without_golden(const std::string& stem) { return stem == "reef_bed"; }

const char* base_of(const std::string& stem) {
  for (const Based& b : kBased)
    if (stem == b.stem) return b.base;
  return "";
}

void expect_matches(const std::string& stem, const std::string& dump) {
  const fs::path file = golden_dir() / (stem + ".tree.jsonl");
  GoldenCheck how;
  how.update = std::getenv("REEF_UPDATE_GOLDEN") != nullptr;
  how.base = base_of(stem);
  std::ostringstream out, err;
  const int code = check_golden(dump, stem, file.string(), how, out, err);
  EXPECT_EQ(code, 0) << out.str() << err.str() << "(REEF_UPDATE_GOLDEN=1 rewrites it)";
  if (!how.update) {
    EXPECT_EQ(tree_lines_base(read_text(file)).value_or(""), how.base) << file;
  }
}

// Every example, then the frame: a golden's base is written before the goldens on it.
TEST(Golden, EveryExampleAndTheTimelineMiddleFrameMatchTheirGoldens) {
  const fs::path examples = fs::path(test::source_dir()) / "examples";
  std::vector<fs::path> specs;
  for (const auto& e : fs::directory_iterator(examples))
    if (e.path().extension() == ".yaml" || e.path().extension() == ".json") specs.push_back(e.path());
  std::sort(specs.begin(), specs.end(), [](const fs::path& a, const fs::path& b) {
    return std::pair(*base_of(a.stem().string()) != 0, a) < std::pair(*base_of(b.stem().string()) != 0, b);
  });
  ASSERT_FALSE(specs.empty());
  for (const fs::path& spec : specs) {
    SCOPED_TRACE(spec.filename().string());
    const LoadedSpec loaded = load_spec(spec.string());
    ASSERT_TRUE(loaded.spec);
    const std::string dump = dump_tree(*loaded.spec);
    EXPECT_EQ(dump, dump_tree(*load_spec(spec.string()).spec)) << "the dump is not deterministic";
    if (without_golden(spec.stem().string())) continue;
    expect_matches(spec.stem().string(), dump);
  }
  // A timeline's middle frame, as `reefc tree SPEC --frame N` prints it.
  const LoadedSpec loaded = load_spec((examples / "escape_response.yaml").string());
  ASSERT_TRUE(loaded.spec && loaded.timeline);
  const std::size_t frame = loaded.timeline->frame_count() / 2;
  Diagnostics d;
  const std::string dump = dump_frame(loaded, loaded.timeline->frame_time(frame), d);
  ASSERT_FALSE(dump.empty());
  ASSERT_EQ(frame, 17u) << "the frame golden's name (and kBased) says 17";
  expect_matches("escape_response.frame_" + std::to_string(frame), dump);
}

// Each golden says what no other does: a based one holds fewer lines than its base, and
// no two goldens hold the same node line (apart from a based one's items and header).
TEST(Golden, BasedGoldensPinOnlyTheirDifference) {
  for (const Based& b : kBased) {
    SCOPED_TRACE(b.stem);
    const std::string own = read_text(golden_dir() / (std::string(b.stem) + ".tree.jsonl"));
    const std::string base = read_text(golden_dir() / b.base);
    std::set<std::string> base_lines;
    std::istringstream in(base);
    for (std::string s; std::getline(in, s);) base_lines.insert(s);
    std::istringstream mine(own);
    std::size_t lines = 0, repeated = 0;
    for (std::string s; std::getline(mine, s);) {
      ++lines;
      if (s.rfind("{\"children\"", 0) == 0 || s.find("\"id\":") != std::string::npos) repeated += base_lines.count(s);
    }
    EXPECT_EQ(repeated, 0u) << "a node line the base already pins";
    EXPECT_LT(lines, base_lines.size());
  }
}

}  // namespace
}  // namespace reef::compiler

namespace reef::compiler {
namespace {

TEST(TreeDump, IdsAreStableUnderUnrelatedEdits) {
  const std::string star = "  - kind: point\n    name: pebble\n    radius: 1\n";
  const std::string ball = "  - kind: segment\n    name: rod\n    a: [0, 0, 0]\n    b: [0, 1, 0]\n    radius: 0.2\n";
  const auto a = nlohmann::json::parse(dump_tree(*load_spec_text("version: 1\nscene:\n" + star + ball, "a.yaml").spec));
  const auto b = nlohmann::json::parse(dump_tree(*load_spec_text("version: 1\nscene:\n" + ball + star, "b.yaml").spec));
  // The rod moved from the second place to the first: its id did not change, only "from".
  EXPECT_EQ(a["items"][1]["root"]["id"], "rod");
  EXPECT_EQ(b["items"][0]["root"]["id"], "rod");
  EXPECT_EQ(a["items"][1]["root"]["from"], "/scene/1");
  EXPECT_EQ(b["items"][0]["root"]["from"], "/scene/0");
  EXPECT_EQ(a["items"][1]["root"]["params"], b["items"][0]["root"]["params"]);
}

}  // namespace
}  // namespace reef::compiler
