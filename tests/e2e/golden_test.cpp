// Golden tree dumps: one per example in tests/golden/. REEF_UPDATE_GOLDEN=1 rewrites them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/timeline/frames.hpp"
#include "support/helpers.hpp"
#include "support/read_text.hpp"

namespace reef::compiler {
namespace {

using test::read_text;

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The first differing line with a little context, so a failure reads like a diff.
std::string first_difference(const std::string& want, const std::string& got) {
  const auto a = lines_of(want), b = lines_of(got);
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  std::ostringstream os;
  os << "first difference at line " << i + 1 << ":\n";
  for (std::size_t k = i >= 2 ? i - 2 : 0; k < std::min(std::max(a.size(), b.size()), i + 3); ++k) {
    if (k < a.size() && (k >= b.size() || a[k] != b[k])) os << "- " << a[k] << "\n";
    if (k < b.size() && (k >= a.size() || a[k] != b[k])) os << "+ " << b[k] << "\n";
    if (k < a.size() && k < b.size() && a[k] == b[k]) os << "  " << a[k] << "\n";
  }
  return os.str();
}

TEST(Golden, EveryExampleMatchesItsTreeDump) {
  const fs::path examples = fs::path(test::source_dir()) / "examples";
  const fs::path golden = fs::path(test::source_dir()) / "tests" / "golden";
  const bool update = std::getenv("REEF_UPDATE_GOLDEN") != nullptr;
  std::vector<fs::path> specs;
  for (const auto& e : fs::directory_iterator(examples))
    if (e.path().extension() == ".yaml" || e.path().extension() == ".json") specs.push_back(e.path());
  std::sort(specs.begin(), specs.end());
  ASSERT_FALSE(specs.empty());
  for (const fs::path& spec : specs) {
    SCOPED_TRACE(spec.filename().string());
    const LoadedSpec loaded = load_spec(spec.string());
    ASSERT_TRUE(loaded.spec);
    const std::string dump = dump_tree(*loaded.spec);
    EXPECT_EQ(dump, dump_tree(*load_spec(spec.string()).spec)) << "the dump is not deterministic";
    const fs::path file = golden / (spec.stem().string() + ".tree.json");
    if (update) {
      std::ofstream(file, std::ios::binary) << dump;
      continue;
    }
    ASSERT_TRUE(fs::exists(file)) << file << " is missing: run with REEF_UPDATE_GOLDEN=1";
    const std::string want = read_text(file);
    EXPECT_TRUE(want == dump) << spec.filename() << " no longer matches " << file.filename() << "\n"
                              << first_difference(want, dump) << "(REEF_UPDATE_GOLDEN=1 rewrites it)";
  }
}

// A timeline's middle frame, as `reefc tree SPEC --frame N` prints it.
TEST(Golden, TimelineMiddleFrameMatchesItsTreeDump) {
  const fs::path spec = fs::path(test::source_dir()) / "examples" / "escape_response.yaml";
  const LoadedSpec loaded = load_spec(spec.string());
  ASSERT_TRUE(loaded.spec && loaded.timeline);
  const std::size_t frame = loaded.timeline->frame_count() / 2;
  Diagnostics d;
  const std::string dump = dump_frame(loaded, loaded.timeline->frame_time(frame), d);
  ASSERT_FALSE(dump.empty());
  const fs::path file = fs::path(test::source_dir()) / "tests" / "golden" / ("escape_response.frame_" + std::to_string(frame) + ".tree.json");
  if (std::getenv("REEF_UPDATE_GOLDEN")) {
    std::ofstream(file, std::ios::binary) << dump;
    return;
  }
  ASSERT_TRUE(fs::exists(file)) << file << " is missing: run with REEF_UPDATE_GOLDEN=1";
  const std::string want = read_text(file);
  EXPECT_TRUE(want == dump) << file.filename() << " no longer matches\n" << first_difference(want, dump);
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
