#pragma once
// reefc's commands as a library: a request in, an exit code out, the results on stdout and
// the diagnostics, progress and reports on stderr exactly as reefc prints them. reefc itself
// only parses its arguments into these requests.
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "reef/mesh/mesh_tree.hpp"

namespace reef::compiler {

// reefc's exit codes (documented in the README).
enum class ExitCode : int {
  ok = 0,
  invalid = 1,   // an invalid spec or a failed compile: nothing is written
  usage = 2,     // a usage or I/O error
  internal = 3,  // a bug in Reef: an unexpected exception or a broken invariant
};

// Once at the start of a program, before any thread: the heap tuned for the mesher.
void prepare_program();

// What the command-line strings name; nullopt and `error` (what was found and expected)
// when they name nothing.
std::optional<QualityPreset> parse_quality(const std::string& name, std::string& error);
// "WxH", each from 16 to 8192.
std::optional<std::pair<int, int>> parse_image_size(const std::string& text, std::string& error);

struct CompileRequest {
  std::string spec;
  std::string output;   // its extension picks the writer (see --help); "-": stdout
  std::string format;   // glb, gltf or html: the writer for stdout; with a file name it must agree
  std::string quality;  // empty: the spec's own preset
  std::string colour = "auto";
  double time_limit = 0;  // seconds; 0: none
  unsigned threads = 0;   // 0: every core
  bool json = false, report = false, quiet = false;
  bool parallel_mesher = false;  // --unreproducible-parallel-mesh
  // --seeds: once per seed, `output` then a template with {name} and {seed}.
  std::optional<std::string> seeds;
  std::string shard, manifest;  // with seeds only
  // A timeline's one frame, by number or at a time in seconds, written as a static scene.
  std::optional<long> frame;
  std::optional<double> time;
  // Called as each spec's mesh step starts: tests count it to see that a refusal meshed nothing.
  std::function<void(const std::string& spec)> on_mesh;
};
// `reefc compile`: one spec, or one per seed, to whatever its output's writer carries: a
// .glb, a .gltf with its .bin, or an .html page; a timeline animated (.glb, .html).
// Everything that can be refused is refused before any meshing, with ExitCode::usage.
ExitCode run_compile(const CompileRequest& request);

struct ValidateRequest {
  std::vector<std::string> files;
  std::string format = "text";  // text, json, github or sarif
  std::string colour = "auto";
  bool warnings_as_errors = false;
  std::size_t max_diagnostics = 100;  // per file, the rest counted in one; 0: all
};
ExitCode run_validate(const ValidateRequest& request);

struct TreeRequest {
  std::string spec, output;  // output empty or "-": stdout
  std::string golden;        // --check
  bool update = false;
  std::string format;        // json or lines; empty: by the output's (or golden's) name, else json
  std::optional<long> frame;  // a timeline's frame
  std::optional<double> time;
  std::string colour = "auto";
};
ExitCode run_tree(const TreeRequest& request);

struct RenderRequest {
  CompileRequest compile;  // spec, output (the PNG), quality, threads, quiet
  std::string from;        // a .glb or .gltf to render instead of a spec
  std::string view = "three_quarter", size = "1024x1024";
  bool sheet = false;
  std::string gif;  // a timeline's animated preview; empty: beside the output
};
ExitCode run_render(const RenderRequest& request);

// `reefc merge PART... -o OUT`: the parts `compile --shard K/N` wrote (every shard of one
// spec compiled with the same options, each once) as one file, the very bytes that
// compiling the whole spec at once writes. Parts that do not make one whole are refused
// with ExitCode::invalid; an unreadable part or an output it cannot write, ExitCode::usage.
struct MergeRequest {
  std::vector<std::string> parts;
  std::string output;  // .glb or .gltf (with its .bin); "-": a .glb on stdout
};
ExitCode run_merge(const MergeRequest& request);

// `reefc schema [--markdown]`.
ExitCode run_schema(bool markdown);

// `reefc explain [CODE]`: a diagnostic code's explanation; every code's summary without one.
ExitCode run_explain(const std::string& code);

// `reefc lsp`: a Language Server Protocol server on stdin and stdout until the client's
// exit: ExitCode::ok after a shutdown request, 1 when the exit (or the end of the input)
// came without one, as the protocol asks.
ExitCode run_lsp();

// Runs a command; an exception escaping it is a bug in Reef, not in the spec: `err` gets
// the error, says so with a hint to report it, and the result is ExitCode::internal.
ExitCode run_guarded(const std::function<ExitCode()>& command, std::ostream& err);

}  // namespace reef::compiler
