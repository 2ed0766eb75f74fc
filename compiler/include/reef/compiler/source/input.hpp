#pragma once
// A spec's bytes from a file, a pipe or stdin ("-"), read with the size limit enforced as
// the bytes arrive: /dev/zero or an endless pipe stops at the limit, never fills memory.
#include <cstddef>
#include <optional>
#include <string>

namespace reef::compiler {

struct SourceRead {
  std::optional<std::string> text;  // the bytes, when read whole and within the limit
  bool too_large = false;           // more than the limit arrived (text is empty then)
  std::size_t size = 0;             // the bytes seen: the file's size when known, else the limit + 1
  std::string error;                // why it could not be read: the system's reason, or what kind of file it is
};

// "-" is stdin, read once per process: every later read of "-" returns the same bytes, so
// that commands which look at a spec twice (a timeline's check, then its load) see one input.
// Regular files and pipes are read; directories, devices and sockets are refused.
SourceRead read_source(const std::string& path, std::size_t max_bytes);

// How a path is named in diagnostics: "<stdin>" for "-".
std::string source_name(const std::string& path);

}  // namespace reef::compiler
