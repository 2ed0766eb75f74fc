#pragma once
// reefc's timeline commands, kept out of main.cpp: compile a timeline to an animated .glb,
// render its phase sheet and animated GIF, dump one frame's tree.
#include <optional>
#include <string>

#include "reef/render/render.hpp"

namespace reef::compiler {

// Whether the spec file holds a `timeline` (read only, not validated).
bool has_timeline(const std::string& path);

struct TimelineCliArgs {
  std::string spec, out, quality;
  unsigned threads = 0;
  double time_limit = 0;
  bool quiet = false, json = false;
  std::string colour = "auto";  // of the diagnostics: auto, always or never
};

// Exit codes as reefc's: 0 success, 1 invalid spec or failed mesh, 2 usage or I/O error.
int timeline_compile(const TimelineCliArgs& args);
// `out` gets a sheet of one frame per phase; `gif` (default: beside `out`) the animated preview.
int timeline_render(const TimelineCliArgs& args, RenderSettings settings, const std::string& gif);
// One frame's canonical tree: at frame `frame`, or at `time` seconds.
int timeline_tree(const std::string& spec, std::optional<long> frame, std::optional<double> time, const std::string& out,
                  const std::string& colour);

}  // namespace reef::compiler
