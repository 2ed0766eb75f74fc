// reefc's commands as a library (reef/compiler/api.hpp): requests in, exit codes out, and
// an escaped exception reported as a bug with its own exit code.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "reef/compiler/api.hpp"
#include "support/helpers.hpp"

namespace reef::compiler {
namespace {

TEST(Api, AnEscapedExceptionIsAnInternalErrorThatSaysItIsABug) {
  std::ostringstream err;
  const ExitCode code = run_guarded([]() -> ExitCode { throw std::logic_error("a broken invariant"); }, err);
  EXPECT_EQ(code, ExitCode::internal);
  EXPECT_EQ(static_cast<int>(code), 3);
  EXPECT_NE(err.str().find("reefc: internal error: a broken invariant\n"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("this is a bug in Reef"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("please report it"), std::string::npos) << err.str();
}

TEST(Api, AnExceptionOfAnyTypeIsAnInternalError) {
  std::ostringstream err;
  EXPECT_EQ(run_guarded([]() -> ExitCode { throw 42; }, err), ExitCode::internal);
  EXPECT_NE(err.str().find("internal error: an exception of unknown type"), std::string::npos) << err.str();
}

TEST(Api, ACommandsOwnExitCodePassesThroughSilently) {
  for (const ExitCode want : {ExitCode::ok, ExitCode::invalid, ExitCode::usage}) {
    std::ostringstream err;
    EXPECT_EQ(run_guarded([want] { return want; }, err), want);
    EXPECT_EQ(err.str(), "");
  }
}

TEST(Api, ParsesWhatTheCommandLineNames) {
  std::string error;
  EXPECT_EQ(parse_quality("final", error), QualityPreset::final);
  EXPECT_FALSE(parse_quality("fast", error));
  EXPECT_EQ(error, "unknown quality 'fast' (expected draft, preview or final)");
  EXPECT_EQ(parse_image_size("640x480", error), (std::pair{640, 480}));
  EXPECT_EQ(error, "");
  for (const char* bad : {"640", "15x480", "640x8193", "axb"}) {
    EXPECT_FALSE(parse_image_size(bad, error)) << bad;
    EXPECT_EQ(error, std::string("--size must be WxH, each from 16 to 8192, found '") + bad + "'");
  }
}

TEST(Api, ValidateThroughTheLibraryGivesReefcsExitCodes) {
  ValidateRequest ok;
  ok.files = {test::source_dir() + "/examples/stomphia_coccinea_72.yaml"};
  EXPECT_EQ(run_validate(ok), ExitCode::ok);
  ValidateRequest bad = ok;
  bad.files.push_back(test::source_dir() + "/tests/specs/invalid/range_scene_too_many_items.yaml");
  EXPECT_EQ(run_validate(bad), ExitCode::invalid);
  ValidateRequest missing = ok;
  missing.files = {test::binary_dir() + "/no/such/spec.yaml"};
  EXPECT_EQ(run_validate(missing), ExitCode::usage);
  ValidateRequest format = ok;
  format.format = "xml";
  EXPECT_EQ(run_validate(format), ExitCode::usage);
}

}  // namespace
}  // namespace reef::compiler
