#pragma once
// Runs the built reefc on a pseudo-terminal (stdout and stderr both), as a person runs it,
// with CI=true (no live progress line) and each given variable set, or unset when its value
// is null. Returns what the terminal received, its "\r\n" read back as "\n".
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <string>
#include <vector>
#include "support/paths.hpp"

namespace reef::test {

struct EnvSetting {
  const char* name;
  const char* value;  // null: unset
};

inline std::string on_terminal(const std::vector<std::string>& args, const std::vector<EnvSetting>& env) {
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (pid < 0) return "forkpty failed";
  if (pid == 0) {
    ::setenv("CI", "true", 1);
    for (const EnvSetting& e : env) {
      if (e.value) ::setenv(e.name, e.value, 1);
      else ::unsetenv(e.name);
    }
    std::vector<char*> argv{const_cast<char*>(REEF_REEFC)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(REEF_REEFC, argv.data());
    ::_exit(127);
  }
  std::string out;
  std::array<char, 4096> buf{};
  for (ssize_t n; (n = ::read(master, buf.data(), buf.size())) > 0;) out.append(buf.data(), static_cast<std::size_t>(n));
  ::close(master);
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::string clean;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!(out[i] == '\r' && i + 1 < out.size() && out[i + 1] == '\n')) clean += out[i];
  return clean;
}

}  // namespace reef::test
