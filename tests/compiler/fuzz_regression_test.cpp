// Every input the spec fuzzer (tests/fuzz) once crashed, hung or ran out of memory on
// (tests/fuzz/regressions), and its minimised corpus (tests/fuzz/corpus): each is checked
// exactly as the fuzzer checks it (tests/fuzz/fuzz_input.hpp), so an input that broke a
// promise there fails here under the ordinary and the sanitizer builds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/population.hpp"
#include "support/helpers.hpp"
#include "support/read_text.hpp"

namespace reef::compiler {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> files_in(const std::string& folder) {
  std::vector<std::string> out;
  const fs::path dir = fs::path(test::source_dir()) / "tests" / "fuzz" / folder;
  if (fs::is_directory(dir))
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

class FuzzRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, KeepsEveryPromiseTheFuzzerChecks) {
  EXPECT_EQ(reef::fuzz::check_input(test::read_text(GetParam())), "");
}

// The corpus (thousands of small inputs) in four quarters, not a ctest entry each: the
// sanitizer tree's shards can run the quarters side by side.
class FuzzCorpus : public ::testing::TestWithParam<int> {};

TEST_P(FuzzCorpus, EveryInputKeepsEveryPromiseTheFuzzerChecks) {
  const std::vector<std::string> inputs = files_in("corpus");
  EXPECT_GT(inputs.size(), 1000u);
  for (std::size_t i = static_cast<std::size_t>(GetParam()); i < inputs.size(); i += 4)
    EXPECT_EQ(reef::fuzz::check_input(test::read_text(inputs[i])), "") << inputs[i];
}

INSTANTIATE_TEST_SUITE_P(Quarter, FuzzCorpus, ::testing::Range(0, 4));

TEST_P(FuzzRegression, LoadsFromItsFileWithoutCrashingAndExplainsErrors) {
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

TEST(FuzzRegressions, AreThere) { EXPECT_FALSE(files_in("regressions").empty()); }

TEST(FuzzRegressions, ASeedBeforeDotDotIsRefused) {
  // Every seed's output normalised to one file: the manifest one line for all of them.
  const std::string input = test::read_text(test::source_dir() + "/tests/fuzz/regressions/population_seed_before_dotdot.yaml");
  ASSERT_NE(input.find("{seed}/../"), std::string::npos);
  EXPECT_NE(check_output_template("out/{seed}/../{name}.glb", 3), "");
}

bool has_code(const LoadedSpec& s, DiagnosticCode code) {
  for (const Diagnostic& d : s.diagnostics.list())
    if (d.code == code) return true;
  return false;
}

LoadedSpec load_regression(const std::string& name) {
  return load_spec(test::source_dir() + "/tests/fuzz/regressions/" + name);
}

TEST(FuzzRegressions, LongNumbersAreReadNotOverflowingTheStack) {
  EXPECT_TRUE(has_code(load_regression("reader_long_integer_stack_overflow.yaml"), DiagnosticCode::not_finite));
  EXPECT_TRUE(has_code(load_regression("reader_long_hex_stack_overflow.yaml"), DiagnosticCode::not_finite));
  EXPECT_TRUE(has_code(load_regression("reader_integer_too_large.yaml"), DiagnosticCode::not_finite));
  EXPECT_TRUE(has_code(load_regression("reader_hex_too_large.yaml"), DiagnosticCode::not_finite));
  const LoadedSpec fraction = load_regression("reader_long_float_stack_overflow.yaml");  // 0.111...: a valid radius
  ASSERT_TRUE(fraction.spec);
  EXPECT_TRUE(fraction.diagnostics.empty());
}

TEST(FuzzRegressions, LongStringsCountTowardsTheAliasLimit) {
  EXPECT_TRUE(has_code(load_regression("reader_alias_long_key_amplification.yaml"), DiagnosticCode::alias_limit));
  // Short strings still count one value each: 10 x 10 aliased values are far below the limit.
  const LoadedSpec ok = load_spec_text(
      "version: 1\nx: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\ny: [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
      "scene: [{kind: point, radius: 1}]\n",
      "t.yaml");
  EXPECT_FALSE(has_code(ok, DiagnosticCode::alias_limit));
}

TEST(FuzzRegressions, BendsWithNoRangeAreRefused) {
  for (const char* name : {"lower_bend_range_denormal.yaml", "lower_stomphia_bend_empty_range.yaml",
                           "lower_stomphia_bend_reversed_range.yaml"}) {
    const LoadedSpec s = load_regression(name);
    EXPECT_FALSE(s.spec) << name;
    EXPECT_TRUE(has_code(s, DiagnosticCode::semantic)) << name;
  }
}

TEST(FuzzRegressions, IntegersWrittenWithAFractionKeepTheirValue) {
  const LoadedSpec s = load_regression("lower_stomphia_cycles_as_floats.yaml");
  ASSERT_TRUE(s.spec);
  std::size_t tips = 0;
  for (const Feature& f : s.spec->features) tips += f.kind == "tentacle_tip" ? 1 : 0;
  EXPECT_EQ(tips, 18u);  // 6.0 + 12
  const LoadedSpec edge = load_regression("lower_controlled_blend_edge_2_32.yaml");
  EXPECT_FALSE(edge.spec);
  EXPECT_TRUE(has_code(edge, DiagnosticCode::unknown_name));
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = fs::path(info.param).filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Inputs, FuzzRegression, ::testing::ValuesIn(files_in("regressions")), test_name);

}  // namespace
}  // namespace reef::compiler
