// `reefc tree SPEC --check GOLDEN [--update]` as a spec writer's CI runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/run_reefc.hpp"
#include "support/read_text.hpp"

namespace reef {
namespace {

using test::read_text;

namespace fs = std::filesystem;

test::ReefcRun reefc(const std::string& args) { return test::run_reefc(args); }

struct GoldenCli : ::testing::Test {
  // ctest runs each test in its own process, in parallel: the folder carries the pid.
  fs::path dir = fs::temp_directory_path() / ("reef_golden_cli_" + std::to_string(::getpid()));
  fs::path spec = dir / "pair.reef.yaml";
  fs::path golden = dir / "tests" / "golden" / "pair.tree.json";
  void SetUp() override { fs::create_directories(golden.parent_path()); }
  void TearDown() override { fs::remove_all(dir); }
  void write_spec(const std::string& second_radius, bool third = false) {
    std::ofstream(spec) << "version: 1\nscene:\n  - kind: union\n    name: pair\n    children:\n"
                        << "      - {kind: point, radius: 1}\n"
                        << "      - {kind: point, radius: " << second_radius << ", centre: [4, 0, 0]}\n"
                        << (third ? "      - {kind: point, radius: 1, centre: [8, 0, 0]}\n" : "");
  }
  test::ReefcRun check(const std::string& extra = "") { return reefc("tree " + spec.string() + " --check " + golden.string() + extra); }
};

TEST_F(GoldenCli, CheckAndUpdateRoundTrip) {
  write_spec("1");
  const test::ReefcRun missing = check();
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("no such golden file"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("--update"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(golden));

  EXPECT_EQ(check(" --update").code, 0);
  const test::ReefcRun dump = reefc("tree " + spec.string());
  ASSERT_EQ(dump.code, 0);
  EXPECT_EQ(read_text(golden), dump.out);  // the golden is exactly `reefc tree`'s output
  const test::ReefcRun same = check();
  EXPECT_EQ(same.code, 0) << same.out << same.err;
  EXPECT_EQ(same.out, "");

  write_spec("2");
  const test::ReefcRun changed = check();
  EXPECT_EQ(changed.code, 1);
  EXPECT_NE(changed.out.find("/items/0/root/children/1/params/shape/radius: 1.0 -> 2.0 (node pair/children/1)"),
            std::string::npos)
      << changed.out;
  EXPECT_EQ(read_text(golden), dump.out);  // a failed check leaves the golden alone

  EXPECT_EQ(check(" --update").code, 0);
  EXPECT_EQ(check().code, 0);
}

// "--update writes atomically: a crash leaves the old one". The new golden is written
// beside the old and renamed over it, so the old file is never truncated in place: a hard
// link to it keeps the old bytes whole, and nothing else is left in the folder.
TEST_F(GoldenCli, UpdateReplacesTheGoldenWithoutWritingIntoTheOldFile) {
  write_spec("1");
  ASSERT_EQ(check(" --update").code, 0);
  const std::string old_bytes = read_text(golden);
  const fs::path link = dir / "old.tree.json";
  fs::create_hard_link(golden, link);
  write_spec("2");
  ASSERT_EQ(check(" --update").code, 0);
  EXPECT_NE(read_text(golden), old_bytes);
  EXPECT_EQ(read_text(link), old_bytes) << "the update wrote into the old file";
  EXPECT_EQ(check().code, 0);
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(golden.parent_path())) ++entries, (void)e;
  EXPECT_EQ(entries, 1u) << "a temporary file was left beside the golden";
}

TEST_F(GoldenCli, AnAddedNodeReadsAsOne) {
  write_spec("1");
  ASSERT_EQ(check(" --update").code, 0);
  write_spec("1", true);
  const test::ReefcRun added = check();
  EXPECT_EQ(added.code, 1);
  EXPECT_NE(added.out.find("added node pair/children/2 (point) at /items/0/root/children/2"), std::string::npos) << added.out;
  EXPECT_EQ(added.out.find("/items/0/root/children/1/"), std::string::npos) << added.out;
}

TEST_F(GoldenCli, UsageAndInvalidSpecs) {
  write_spec("1");
  EXPECT_EQ(reefc("tree " + spec.string() + " --update").code, 2);  // --update needs --check
  EXPECT_EQ(reefc("tree " + spec.string() + " -o " + (dir / "x.json").string() + " --check " + golden.string()).code, 2);
  EXPECT_FALSE(fs::exists(dir / "x.json"));
  std::ofstream(spec) << "version: 1\nscene:\n  - kind: point\n    radus: 1\n";
  const test::ReefcRun invalid = check(" --update");
  EXPECT_EQ(invalid.code, 1);
  EXPECT_NE(invalid.err.find("unknown key 'radus'"), std::string::npos) << invalid.err;
  EXPECT_FALSE(fs::exists(golden));  // nothing written for an invalid spec
}

}  // namespace
}  // namespace reef
