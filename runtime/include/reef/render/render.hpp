#pragma once
// A small software rasteriser for previews: vertex colours, soft light, neutral ground.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "reef/mesh/mesh.hpp"
#include "reef/status.hpp"

namespace reef {

enum class View : std::uint8_t { three_quarter, front, top, side, iso };
std::optional<View> view_from_name(std::string_view name);

struct RenderSettings {
  int width = 1024;
  int height = 1024;
  View view = View::three_quarter;
  bool sheet = false;   // four views (front, side, top, iso) in one image
  int supersample = 2;  // samples per pixel along each axis, for smooth edges
  std::optional<Box> fit;  // frame this box instead of the meshes' own (one framing for a whole animation)
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, top row first
  std::array<std::uint8_t, 3> pixel(int x, int y) const {
    const std::size_t i = 3 * (std::size_t(y) * std::size_t(width) + std::size_t(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// The background colour at row y of an image of height h (a soft vertical gradient).
std::array<std::uint8_t, 3> background_at(int y, int height);

Image render(std::span<const Mesh> meshes, const RenderSettings& settings);
Status write_png(const Image& image, const std::string& path);

}  // namespace reef
