#pragma once
// Animated GIF previews through giflib: each frame quantised to its own 256-colour palette.
#include <string>
#include <vector>

#include "reef/render/render.hpp"
#include "reef/status.hpp"

namespace reef {

// Writes `frames` (all of one size) as a looping animated GIF, `delay_seconds` per frame.
Status write_gif(const std::vector<Image>& frames, double delay_seconds, const std::string& path);

}  // namespace reef
