#pragma once
// reefc's timeline commands beside the pipeline: a timeline's phase sheet and animated GIF,
// and one frame's tree dump.
#include <optional>
#include <string>

#include "reef/compiler/timeline/frames.hpp"
#include "reef/render/render.hpp"

namespace reef::compiler {

// Exit codes as reefc's: 0 success, 1 invalid spec or failed mesh, 2 usage or I/O error.
// `out` gets a sheet of one frame per phase; `gif` (default: beside `out`) the animated preview.
int timeline_render(const LoadedSpec& loaded, const TimelineResult& result, RenderSettings settings, const std::string& out,
                    const std::string& gif, bool quiet);
// One frame's canonical tree: at frame `frame`, or at `time` seconds.
int timeline_tree(const std::string& spec, std::optional<long> frame, std::optional<double> time, const std::string& out);

}  // namespace reef::compiler
