// reefc: parses its arguments into the library's requests (reef/compiler/api.hpp) and runs
// them. Exit codes: 0 success, 1 invalid spec or failed compile, 2 usage or I/O error,
// 3 an internal error (a bug in Reef).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "reef/compiler/api.hpp"
#include "reef/compiler/api/watch.hpp"
#include "reef/compiler/source/diagnostic.hpp"
#include "reef/compiler/version.hpp"

using namespace reef::compiler;

namespace {

// Each subcommand's --help ends with examples and the exit codes (the man page shows them too).
std::string footer(const std::string& examples) {
  return "\nExamples:\n" + examples +
         "\nExit codes: 0 success; 1 an invalid spec or a failed compile (nothing written); 2 a usage or I/O "
         "error; 3 an internal error, a bug in Reef (please report it with the spec and the command line).";
}

constexpr const char* kColourHelp = "Colour text diagnostics: auto (on a terminal, unless NO_COLOR is set), always or never";

CLI::App* add_compile(CLI::App& app, CompileRequest& ca, std::string& seeds) {
  auto* compile = app.add_subcommand("compile", "Compile a spec to a .glb, .gltf or .html");
  compile->add_option("spec", ca.spec, "The spec file (YAML or JSON)")->required();
  compile->add_option("-o,--output", ca.output,
                      "The output file, its extension (in any case) choosing the writer: .glb, .gltf with a .bin beside "
                      "it, or .html (a page to look at, playing a timeline); - for stdout")
      ->required();
  compile->add_option("--format", ca.format, "glb, gltf or html: what -o - writes (default glb); with a file name it must agree");
  compile->add_option("--quality", ca.quality, "Override the spec's mesh preset: draft, preview or final");
  compile->add_option("--time-limit", ca.time_limit, "Give up after this many seconds of meshing")->check(CLI::NonNegativeNumber);
  compile->add_option("--threads", ca.threads, "Scene items meshed at once (default: all cores)");
  compile->add_flag("--unreproducible-parallel-mesh", ca.parallel_mesher,
                    "Mesh each item on every core with Mesh_3's parallel mode: faster, but the output then differs "
                    "from run to run");
  compile->add_flag("--json", ca.json, "Print a machine-readable summary to stdout");
  compile->add_flag("--report", ca.report, "Print the mesh report to stderr");
  compile->add_flag("-q,--quiet", ca.quiet, "No progress output");
  compile->add_option("--frame", ca.frame, "A timeline's frame N (from 0) alone, as a static file");
  compile->add_option("--time", ca.time, "A timeline's frame at T seconds alone, as a static file");
  compile->add_option("--seeds", seeds, "Compile once per seed (1-100, 1,5,9, 3-7,20); -o is then a template with {name} and {seed}");
  compile->add_option("--shard", ca.shard,
                      "Only the K-th of N shards, K/N: of the spec's items (balanced by their estimated cost) to a .glb "
                      "part for reefc merge; with --seeds, of the seeds (round-robin over the sorted seeds)");
  compile->add_option("--manifest", ca.manifest, "With --seeds: the JSON Lines manifest (default: manifest.jsonl beside the outputs)");
  compile->add_option("--color", ca.colour, kColourHelp)->check(CLI::IsMember({"auto", "always", "never"}));
  compile->footer(footer(
      "  reefc compile examples/stomphia_coccinea_72.yaml -o anemone.glb\n"
      "  reefc compile spec.yaml -o page.html --quality draft\n"
      "  reefc compile spec.yaml --seeds 1-100 -o 'out/{name}-{seed}.glb' --shard 1/4\n"));
  return compile;
}

CLI::App* add_validate(CLI::App& app, ValidateRequest& v) {
  auto* validate = app.add_subcommand("validate", "Check specs without compiling them (exit 0 valid, 1 invalid, 2 I/O error)");
  validate->add_option("files", v.files, "Spec files")->required();
  validate->add_option("--format", v.format,
                       "Diagnostics as text (file:line:col: error: ..., with the source line), json, github, or sarif "
                       "(one SARIF 2.1.0 log for all the files)");
  validate->add_flag("--warnings-as-errors", v.warnings_as_errors, "Fail on warnings too");
  validate->add_option("--max-diagnostics", v.max_diagnostics,
                       "Diagnostics shown per file; one more counts the rest (0: all)")
      ->capture_default_str();
  validate->add_option("--color", v.colour, kColourHelp)->check(CLI::IsMember({"auto", "always", "never"}));
  validate->footer(footer(
      "  reefc validate specs/*.yaml\n"
      "  reefc validate --format sarif specs/*.yaml > reef.sarif\n"));
  return validate;
}

CLI::App* add_tree(CLI::App& app, TreeRequest& t) {
  auto* tree = app.add_subcommand("tree", "Print the compiled BlobTree as canonical JSON, or one node per line");
  tree->add_option("spec", t.spec, "The spec file")->required();
  auto* tree_out = tree->add_option("-o,--output", t.output, "Write to a file instead of stdout");
  auto* tree_check = tree->add_option("--check", t.golden,
                                      "Compare with this golden dump, as values (numbers within 1e-7 relative + 1e-9 "
                                      "absolute): exit 0 on a match, 1 with a diff (or no golden), 2 when it cannot be read")
                         ->excludes(tree_out);
  tree->add_flag("--update", t.update, "With --check: rewrite the golden to the current tree")->needs(tree_check);
  tree->add_option("--format", t.format,
                   "json (default), or lines: reef-tree-lines, one node per line, 9 significant digits, no derived "
                   "fields (the golden form). A .jsonl file (-o or --check) is lines, a .json file JSON")
      ->check(CLI::IsMember({"json", "lines"}));
  tree->add_option("--frame", t.frame, "A timeline's frame N, from 0");
  tree->add_option("--time", t.time, "A timeline's frame at T seconds");
  tree->add_option("--color", t.colour, kColourHelp)->check(CLI::IsMember({"auto", "always", "never"}));
  tree->footer(footer(
      "  reefc tree spec.yaml -o spec.tree.json\n"
      "  reefc tree spec.yaml --check tests/golden/spec.tree.jsonl [--update]\n"
      "  reefc tree spec.yaml --format lines\n"
      "  reefc tree examples/escape_response.yaml --frame 17\n"));
  return tree;
}

CLI::App* add_render(CLI::App& app, RenderRequest& r) {
  auto* rend = app.add_subcommand("render", "Render a preview PNG of a spec or of a written .glb");
  rend->add_option("spec", r.compile.spec, "The spec file");
  rend->add_option("-o,--output", r.compile.output, "The PNG to write")->required();
  rend->add_option("--from", r.from, "Render this .glb or .gltf instead of compiling a spec");
  rend->add_option("--view", r.view, "front, top, side, iso or three_quarter (default)");
  rend->add_option("--size", r.size, "Image size WxH (default 1024x1024)");
  rend->add_flag("--sheet", r.sheet, "Four views (front, side, top, iso) in one image");
  rend->add_option("--gif", r.gif, "A timeline's animated preview (default: the output with .gif)");
  rend->add_option("--threads", r.compile.threads, "Meshes made at once (default: all cores)");
  rend->add_option("--quality", r.compile.quality, "Mesh preset when compiling a spec");
  rend->add_flag("--unreproducible-parallel-mesh", r.compile.parallel_mesher,
                 "Mesh on every core with Mesh_3's parallel mode: faster, not reproducible");
  rend->add_flag("-q,--quiet", r.compile.quiet, "No progress output");
  rend->add_option("--color", r.compile.colour, kColourHelp)->check(CLI::IsMember({"auto", "always", "never"}));
  rend->footer(footer(
      "  reefc render spec.yaml -o preview.png --view iso --size 640x480\n"
      "  reefc render --from anemone.glb -o preview.png\n"));
  return rend;
}

CLI::App* add_merge(CLI::App& app, MergeRequest& m) {
  auto* merge = app.add_subcommand("merge", "Assemble the parts of compile --shard K/N into the one file of a whole compile");
  merge->add_option("parts", m.parts, "Every part, once: the .glb files compile --shard 1/N ... N/N wrote")->required();
  merge->add_option("-o,--output", m.output, "The whole: a .glb, or a .gltf with its .bin beside it; - for a .glb on stdout")->required();
  merge->footer(footer(
      "  reefc compile bed.yaml --shard 1/2 -o part-1.glb && reefc compile bed.yaml --shard 2/2 -o part-2.glb\n"
      "  reefc merge part-*.glb -o bed.glb\n"));
  return merge;
}

CLI::App* add_watch(CLI::App& app, WatchRequest& w) {
  auto* watch = app.add_subcommand("watch", "Recompile a spec on every save and show it in a browser, live");
  watch->add_option("spec", w.spec, "The spec file (YAML or JSON)")->required();
  watch->add_option("--port", w.port, "The port to serve on (default 8765); 0: any free one, printed on stdout");
  watch->add_option("--quality", w.quality,
                    "After the draft, mesh again at this preset: draft, preview or final (default: the spec's own)");
  watch->add_option("--host", w.host,
                    "The address to serve on (default 127.0.0.1, this machine only); another makes the page reachable "
                    "from the network");
  watch->add_option("--color", w.colour, kColourHelp)->check(CLI::IsMember({"auto", "always", "never"}));
  watch->footer(footer(
      "  reefc watch examples/stomphia_coccinea_72.yaml            # then open http://127.0.0.1:8765/\n"
      "  reefc watch spec.yaml --port 0 --quality preview\n"
      "Serves GET / (the viewer page, which swaps in each new model and keeps its camera), GET /model.glb (the last\n"
      "good model), GET /status.json (state ok, compiling or error; revision; diagnostics; timings) and GET /events\n"
      "(server-sent events). Ctrl-C or SIGTERM stops it (exit 0).\n"));
  return watch;
}

// A first argument that is no option and names no subcommand: said with the closest name
// (CLI11 would only say that a subcommand is required).
std::optional<std::string> unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-' || argv[1][0] == '\0') return std::nullopt;
  const std::string word = argv[1];
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
  if (std::find(names.begin(), names.end(), word) != names.end()) return std::nullopt;
  std::string out = "reefc: unknown command '" + printable(word) + "'";
  if (const std::string guess = closest_match(word, names); !guess.empty()) out += " (did you mean '" + guess + "'?)";
  out += "; the commands are";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i == 0 ? " " : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out + " (reefc --help)\n";
}

// Each line printable, line breaks kept.
std::string printable_lines(const std::string& text) {
  std::string out;
  std::size_t from = 0;
  while (from < text.size()) {
    const std::size_t nl = std::min(text.find('\n', from), text.size());
    out += printable(std::string_view(text).substr(from, nl - from));
    if (nl < text.size()) out += '\n';
    from = nl + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  prepare_program();
  CLI::App app{"reefc: compiles creature specs (YAML or JSON) into watertight, 2-manifold, coloured glTF."};
  app.set_version_flag("--version", std::string("reefc ") + kReefVersion);
  app.require_subcommand(1);
  CompileRequest ca;
  std::string seeds;
  ValidateRequest vr;
  TreeRequest tr;
  RenderRequest rr;
  CLI::App* compile = add_compile(app, ca, seeds);
  CLI::App* validate = add_validate(app, vr);
  CLI::App* tree = add_tree(app, tr);
  CLI::App* rend = add_render(app, rr);
  bool markdown = false;
  auto* schema = app.add_subcommand("schema", "Print the spec's JSON Schema");
  schema->add_flag("--markdown", markdown, "Print the readable reference instead");
  schema->footer(footer("  reefc schema > reef.schema.json\n  reefc schema --markdown > REFERENCE.md\n"));
  std::string code;
  auto* explain = app.add_subcommand("explain", "Explain a diagnostic code (unknown-key, syntax-error, ...); all codes without one");
  explain->add_option("code", code, "The code, as diagnostics print it in [brackets]");
  explain->footer(footer("  reefc explain unknown-key\n  reefc explain\n"));
  auto* lsp = app.add_subcommand("lsp", "Serve the Language Server Protocol on stdin and stdout (an editor starts it)");
  lsp->footer("\nAn editor's LSP client runs it: diagnostics as `reefc validate` gives them, hover text and completion "
              "from the schema, go-to-definition for the names in `contact` and a bed's `onto` (docs/editors.md).\n\nExamples:\n"
              "  reefc lsp\n\nExit codes: 0 after the client's shutdown and exit; 1 when the client exits (or the input "
              "ends) without a shutdown; 3 an internal error, a bug in Reef.");
  MergeRequest mr;
  CLI::App* merge = add_merge(app, mr);
  WatchRequest wr;
  CLI::App* watch = add_watch(app, wr);
  if (const auto unknown = unknown_command(app, argc, argv)) {
    std::cerr << *unknown;
    return static_cast<int>(ExitCode::usage);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11's messages quote the arguments: printable, as every text reefc is given.
    std::ostringstream out, err;
    const int status = app.exit(e, out, err);
    std::cout << out.str();
    std::cerr << printable_lines(err.str());
    return status == 0 ? 0 : static_cast<int>(ExitCode::usage);
  }
  const auto command = [&]() -> ExitCode {
    // Given at all, --seeds makes a population: an empty one is refused, not ignored.
    if (compile->count("--seeds")) ca.seeds = seeds;
    if (*compile) return run_compile(ca);
    if (*validate) return run_validate(vr);
    if (*tree) return run_tree(tr);
    if (*rend) return run_render(rr);
    if (*merge) return run_merge(mr);
    if (*watch) return run_watch(wr);
    if (*schema) return run_schema(markdown);
    if (*explain) return run_explain(code);
    if (*lsp) return run_lsp();
    return ExitCode::usage;
  };
  return static_cast<int>(run_guarded(command, std::cerr));
}
