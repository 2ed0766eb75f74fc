// `reefc lsp`: the server of compiler/src/lsp/ on the process's stdin and stdout.
#include <unistd.h>

#include <csignal>

#include "reef/compiler/api.hpp"
#include "reef/compiler/lsp/server.hpp"

namespace reef::compiler {

ExitCode run_lsp() {
  std::signal(SIGPIPE, SIG_IGN);  // an editor that goes away ends the server at its next write, not by a signal
  return lsp::serve(STDIN_FILENO, STDOUT_FILENO) == 0 ? ExitCode::ok : ExitCode::invalid;
}

}  // namespace reef::compiler
