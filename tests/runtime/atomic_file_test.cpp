// Files written whole or not at all, with unnamed files (O_TMPFILE) and, as on a file
// system without them, with a hidden named file beside the target.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "reef/io/atomic_file.hpp"
#include "support/paths.hpp"

namespace reef {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> listed(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::span<const unsigned char> bytes_of(const std::string& s) {
  return {reinterpret_cast<const unsigned char*>(s.data()), s.size()};
}

class AtomicFileTest : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    AtomicFile::use_unnamed_files(GetParam());
    dir_ = fs::path(REEF_BINARY_DIR) / (std::string("atomic_file_") + (GetParam() ? "unnamed" : "named"));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { AtomicFile::use_unnamed_files(true); }
  fs::path dir_;
};

// The whole file takes the target's name; nothing else is left in the folder.
TEST_P(AtomicFileTest, ACommittedFileReplacesTheTargetAndLeavesNothingElse) {
  const fs::path target = dir_ / "out.glb";
  ASSERT_TRUE(write_file_atomically(target.string(), bytes_of("first")).ok());
  {
    AtomicFile f(target.string());
    ASSERT_TRUE(f.status().ok()) << f.status().message;
    f.append(bytes_of("sec"));
    f.append(bytes_of("ond"));
    ASSERT_TRUE(f.commit().ok());
  }
  EXPECT_EQ(contents(target), "second");
  EXPECT_EQ(listed(dir_), std::vector<std::string>{"out.glb"});
}

// A file never committed (a failure, an exception) leaves the earlier file as it was and
// no other file: a named one is removed, an unnamed one never had a name.
TEST_P(AtomicFileTest, AFileNeverCommittedLeavesTheEarlierOneAndNoOther) {
  const fs::path target = dir_ / "out.glb";
  ASSERT_TRUE(write_file_atomically(target.string(), bytes_of("first")).ok());
  {
    AtomicFile f(target.string());
    f.append(bytes_of("half of it"));
    EXPECT_EQ(listed(dir_).size(), GetParam() ? 1u : 2u);  // the named one shows while it is written
  }
  EXPECT_EQ(contents(target), "first");
  EXPECT_EQ(listed(dir_), std::vector<std::string>{"out.glb"});
}

TEST_P(AtomicFileTest, AFolderThatIsNotThereIsAnIoErrorWithTheSystemsReason) {
  AtomicFile f((dir_ / "no" / "out.glb").string());
  EXPECT_EQ(f.status().code, StatusCode::io_error);
  EXPECT_NE(f.status().message.find("No such file or directory"), std::string::npos) << f.status().message;
}

INSTANTIATE_TEST_SUITE_P(Both, AtomicFileTest, ::testing::Bool(),
                         [](const auto& p) { return p.param ? "Unnamed" : "Named"; });

}  // namespace
}  // namespace reef
