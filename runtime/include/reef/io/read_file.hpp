#pragma once
#include <optional>
#include <string>

namespace reef {

// A file's bytes; nullopt when it cannot be opened or a read fails (a folder, an I/O error).
std::optional<std::string> read_file(const std::string& path);

}  // namespace reef
