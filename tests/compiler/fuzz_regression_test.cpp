// Every input the spec fuzzer (tests/fuzz) once crashed, hung or ran out of memory on:
// each must now load without crashing, and an invalid one must say why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "support/helpers.hpp"

namespace reef::compiler {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> regression_files() {
  std::vector<std::string> out;
  const fs::path dir = fs::path(test::source_dir()) / "tests" / "fuzz" / "regressions";
  if (fs::is_directory(dir))
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

class FuzzRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, LoadsWithoutCrashingAndExplainsErrors) {
  const LoadedSpec loaded = load_spec(GetParam());
  EXPECT_FALSE(loaded.io_failed);
  for (const Diagnostic& d : loaded.diagnostics.list()) EXPECT_FALSE(d.message.empty()) << format_diagnostic(d, DiagnosticFormat::text);
  if (loaded.spec) {
    EXPECT_FALSE(loaded.diagnostics.has_errors());
    EXPECT_FALSE(dump_tree(*loaded.spec).empty());
  } else {
    EXPECT_TRUE(loaded.diagnostics.has_errors()) << "an invalid spec must report at least one error";
  }
}

TEST(FuzzRegressions, AreThere) { EXPECT_FALSE(regression_files().empty()); }

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = fs::path(info.param).filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Inputs, FuzzRegression, ::testing::ValuesIn(regression_files()), test_name);

}  // namespace
}  // namespace reef::compiler
