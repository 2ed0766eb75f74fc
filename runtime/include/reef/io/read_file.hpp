#pragma once
#include <optional>
#include <string>

namespace reef {

// A file's bytes; nullopt when it cannot be opened. A folder reads as "" (as a stream does).
std::optional<std::string> read_file(const std::string& path);

}  // namespace reef
