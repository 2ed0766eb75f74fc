#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace reef {

// An sRGB colour with components in [0, 1]; converted to linear only for export.
struct Colour {
  double r = 0.8, g = 0.8, b = 0.8;
  bool operator==(const Colour&) const = default;
};

std::optional<Colour> colour_from_hex(std::string_view hex);  // "#rrggbb"
std::string colour_to_hex(const Colour& c);
double srgb_to_linear(double c);

inline Colour mix(const Colour& a, const Colour& b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

}  // namespace reef
