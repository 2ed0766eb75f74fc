#include "reef/io/read_file.hpp"

#include <fstream>

namespace reef {

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string out;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) out.append(buf, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return std::nullopt;  // a read failed part way (a folder, an I/O error)
  return out;
}

}  // namespace reef
