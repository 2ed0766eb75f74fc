#include "reef/format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace reef {

std::string format_number(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "infinity" : "-infinity";
  if (x == 0) return "0";
  if (std::floor(x) == x && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  char buf[64];
  std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  std::string shortest(buf, r.ptr);
  std::size_t digits = 0;
  bool leading = true;
  for (char c : shortest) {
    if (c == 'e' || c == 'E') break;
    if (c < '0' || c > '9') continue;
    if (c != '0') leading = false;
    if (!leading) ++digits;
  }
  if (r.ec != std::errc() || digits > 8) {
    // Six significant digits, but never fewer than the integer part needs.
    const int whole = std::abs(x) >= 1 ? static_cast<int>(std::floor(std::log10(std::abs(x)))) + 1 : 1;
    r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, std::max(6, whole + 1));
    shortest.assign(buf, r.ptr);
  }
  return shortest;
}

}  // namespace reef
