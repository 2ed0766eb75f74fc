#pragma once
// Runs the built reefc as a user's shell would (CI=true: no live progress line), with its
// exit code, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include "support/paths.hpp"

namespace reef::test {

struct ReefcRun {
  int code = -1;
  std::string out, err;
};

// A shell command's exit code, stdout and stderr.
inline ReefcRun run_command(const std::string& command) {
  // ctest runs tests in parallel processes: the stderr file carries the pid.
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() / ("reef_run_reefc_err_" + std::to_string(::getpid()));
  ReefcRun r;
  FILE* pipe = ::popen((command + " 2>" + err_file.string()).c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0;) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(err_file);
  return r;
}

inline ReefcRun run_reefc(const std::string& args) { return run_command(std::string("CI=true ") + REEF_REEFC + " " + args); }

}  // namespace reef::test
