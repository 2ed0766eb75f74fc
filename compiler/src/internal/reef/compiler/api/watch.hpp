#pragma once
// `reefc watch`: the spec recompiled on every save, through the one pipeline, and served to
// a browser (cpp-httplib). Built into reefc alone, not into the installed library, so that
// the library needs no HTTP server.
#include <string>

#include "reef/compiler/api.hpp"

namespace reef::compiler {

struct WatchRequest {
  std::string spec;
  std::string host = "127.0.0.1";  // another interface only when asked for by name
  int port = 8765;                 // 0: any free port (the one chosen is printed)
  std::string quality;             // after the draft; empty: the spec's own preset
  std::string colour = "auto";     // the diagnostics on stderr
};

// Serves GET / (the viewer page, live), GET /model.glb (the last good model), GET
// /status.json and GET /events (server-sent events) until SIGINT or SIGTERM (exit 0).
// Refused with ExitCode::usage before serving: a bad quality, a spec that cannot be read,
// an address that cannot be listened on (a port in use).
ExitCode run_watch(const WatchRequest& request);

}  // namespace reef::compiler
