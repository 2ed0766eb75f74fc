#pragma once
#include <span>
#include <string>

#include "reef/status.hpp"

namespace reef {

// Writes the whole file or nothing: the bytes go to an unnamed file in the target's
// folder, which only takes the target's name once complete. A crash, even kill -9,
// leaves no partial file and the earlier file intact.
Status write_file_atomically(const std::string& path, std::span<const unsigned char> bytes);

}  // namespace reef
