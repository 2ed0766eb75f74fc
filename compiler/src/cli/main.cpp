// reefc: thin wiring of the stages. Exit codes: 0 success, 1 invalid spec or failed
// compile, 2 usage or I/O error.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/golden.hpp"
#include "reef/compiler/dump/reference.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/population.hpp"
#include "reef/compiler/source/excerpt.hpp"
#include "reef/compiler/source/sarif.hpp"
#include "reef/compiler/timeline/cli.hpp"
#include "reef/export/gltf.hpp"
#include "reef/export/html.hpp"
#include "reef/io/atomic_file.hpp"
#include "reef/mesh/heap.hpp"
#include "reef/render/render.hpp"

using namespace reef;
using namespace reef::compiler;

namespace {

constexpr int kOk = 0, kInvalid = 1, kUsage = 2;

struct Clock {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
};

// Progress: a live line on a terminal, one line per stage otherwise (CI, pipes, --quiet).
struct Progress {
  bool quiet = false;
  bool live = false;
  explicit Progress(bool q) : quiet(q) {
    const char* ci = std::getenv("CI");
    live = !q && isatty(STDERR_FILENO) && !(ci && *ci && std::string(ci) != "false" && std::string(ci) != "0");
  }
  void stage(const std::string& name, double seconds) const {
    if (quiet) return;
    if (live) std::fprintf(stderr, "\r\033[K");
    std::fprintf(stderr, "reefc: %-10s %7.3f s\n", name.c_str(), seconds);
  }
  void meshing(const std::string& item, std::size_t evaluations, std::size_t expected, double elapsed) const {
    if (!live) return;
    // The estimate can run short: past it the bar stays full and says "finishing".
    const double done = expected ? std::min(1.0, double(evaluations) / double(expected)) : 0.0;
    const int width = 24, filled = static_cast<int>(done * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    if (done > 0.02 && done < 1.0)
      std::fprintf(stderr, "\r\033[Kreefc: meshing %s [%s] %3.0f%% ~%.1f s left", item.c_str(), bar.c_str(), 100 * done,
                   elapsed * (1 - done) / done);
    else
      std::fprintf(stderr, "\r\033[Kreefc: meshing %s [%s] %s", item.c_str(), bar.c_str(), done >= 1.0 ? "finishing" : "");
    std::fflush(stderr);
  }
};

ColourMode colour_mode = ColourMode::automatic;  // --color

// Text diagnostics carry their source line and caret, coloured on a terminal (`fd` is the
// stream's); json and github are one line each.
void print_diagnostics(const LoadedSpec& loaded, DiagnosticFormat format, std::ostream& os, int fd) {
  const bool colour = use_colour(colour_mode, isatty(fd) == 1, std::getenv("NO_COLOR"));
  const SourceLines lines(loaded.source);
  for (const Diagnostic& x : loaded.diagnostics.list())
    os << (format == DiagnosticFormat::text ? format_text_diagnostic(x, lines, colour) : format_diagnostic(x, format) + "\n");
}

std::optional<DiagnosticFormat> format_from(const std::string& s) {
  if (s == "text") return DiagnosticFormat::text;
  if (s == "json") return DiagnosticFormat::json;
  if (s == "github") return DiagnosticFormat::github;
  return std::nullopt;
}

// Loads a spec and reports its diagnostics; the exit code when it failed.
std::optional<int> load_or_report(const std::string& path, LoadedSpec& loaded) {
  loaded = load_spec(path);
  if (loaded.spec) {
    print_diagnostics(loaded, DiagnosticFormat::text, std::cerr, STDERR_FILENO);
    return std::nullopt;
  }
  print_diagnostics(loaded, DiagnosticFormat::text, std::cerr, STDERR_FILENO);
  return loaded.io_failed ? kUsage : kInvalid;
}

int cmd_validate(const std::vector<std::string>& files, const std::string& format_name, bool warnings_as_errors) {
  const bool sarif = format_name == "sarif";  // one log for all the files, printed at the end
  const auto format = format_from(format_name);
  if (!format && !sarif) {
    std::cerr << "reefc validate: unknown format '" << format_name << "' (expected text, json, github or sarif)\n";
    return kUsage;
  }
  int code = kOk;
  std::vector<LoadedSpec> all;
  for (const std::string& f : files) {
    LoadedSpec loaded = load_spec(f);
    loaded.diagnostics.sort();
    if (!sarif) print_diagnostics(loaded, *format, std::cout, STDOUT_FILENO);
    bool invalid = !loaded.spec;
    if (warnings_as_errors && !loaded.diagnostics.empty()) invalid = true;
    if (loaded.io_failed) code = kUsage;
    else if (invalid && code == kOk) code = kInvalid;
    if (sarif) all.push_back(std::move(loaded));
  }
  if (sarif) {
    std::vector<Diagnostic> diagnostics;
    SourceTexts sources;
    for (std::size_t i = 0; i < all.size(); ++i) {
      diagnostics.insert(diagnostics.end(), all[i].diagnostics.list().begin(), all[i].diagnostics.list().end());
      sources.emplace(files[i], all[i].source);
    }
    std::cout << format_sarif(diagnostics, sources, kReefVersion) << "\n";
  }
  return code;
}

int cmd_tree(const std::string& path, const std::string& out, const std::string& golden, bool update) {
  LoadedSpec loaded;
  if (auto code = load_or_report(path, loaded)) return *code;
  const std::string dump = dump_tree(*loaded.spec);
  if (!golden.empty()) return check_golden(dump, path, golden, update, std::cout, std::cerr);
  if (out.empty() || out == "-") {
    std::cout << dump;
    return kOk;
  }
  const Status s = write_file_atomically(out, std::span(reinterpret_cast<const unsigned char*>(dump.data()), dump.size()));
  if (!s.ok()) {
    std::cerr << "reefc: error: " << s.message << "\n";
    return kUsage;
  }
  return kOk;
}

struct CompileArgs {
  std::string spec, out, quality;
  bool json = false, quiet = false, report = false;
  bool parallel_mesher = false;  // --unreproducible-parallel-mesh
  double time_limit = 0;
  unsigned threads = 0;
};

nlohmann::ordered_json report_json(const ItemMesh& m, const CompiledSpec& spec) {
  const MeshReport& r = m.result.report;
  const Fidelity& f = r.fidelity;
  nlohmann::ordered_json j{{"name", m.name},
                           {"triangles", m.result.mesh.triangles.size()},
                           {"vertices", m.result.mesh.positions.size()},
                           {"components", f.components},
                           {"genus", f.genus},
                           {"max_vertex_error", f.max_vertex_error},
                           {"mean_vertex_error", f.mean_vertex_error},
                           {"max_centroid_error", f.max_centroid_error},
                           {"mean_centroid_error", f.mean_centroid_error},
                           {"max_error_relative", f.max_relative()},
                           {"field_evaluations", r.field_evaluations},
                           {"expected_evaluations", r.expected_evaluations},
                           {"facet_distance", r.settings.facet_distance},
                           {"facet_size", r.settings.facet_size},
                           {"seconds", r.seconds},
                           {"mesher_seconds", r.mesher_seconds},
                           {"manifold_pass", r.manifold_pass},
                           {"check_seconds", r.check_seconds}};
  // The anemone's tentacles per cycle, innermost first: what the emergent mode reached.
  std::vector<int> per_cycle;
  for (const Feature& base : spec.features)
    if (base.item == m.name && base.kind == "tentacle_base" && base.group >= 0) {
      if (per_cycle.size() <= std::size_t(base.group)) per_cycle.resize(std::size_t(base.group) + 1, 0);
      ++per_cycle[std::size_t(base.group)];
    }
  if (!per_cycle.empty()) j["tentacles_per_cycle"] = per_cycle;
  for (const char* kind : {"tentacle_tip", "arm", "bump"}) {
    const Coverage c = feature_coverage(m.result.mesh, spec.features, m.name, kind);
    if (c.total > 0) j[std::string(kind) + "s_present"] = {{"present", c.present}, {"total", c.total}, {"fraction", c.fraction()}};
  }
  return j;
}

// Compiles a spec to meshes; fills `meshes` or returns an exit code.
std::optional<int> compile_meshes(const CompileArgs& a, LoadedSpec& loaded, std::vector<NamedMesh>& meshes,
                                  nlohmann::ordered_json& summary, QualityPreset& preset) {
  const Progress progress(a.quiet || a.json);
  Clock clock;
  if (auto code = load_or_report(a.spec, loaded)) return code;
  summary["stages"].push_back({{"stage", "load"}, {"seconds", clock.seconds()}});
  progress.stage("load", clock.seconds());
  CompileOptions opt;
  if (!a.quality.empty()) {
    const auto q = preset_from_name(a.quality);
    if (!q) {
      std::cerr << "reefc: unknown quality '" << a.quality << "' (expected draft, preview or final)\n";
      return kUsage;
    }
    opt.quality = q;
  }
  preset = opt.quality.value_or(loaded.spec->preset);
  opt.time_limit_seconds = a.time_limit;
  opt.threads = a.threads;
  opt.parallel_mesher = a.parallel_mesher;
  if (a.parallel_mesher && !a.quiet)
    std::cerr << "reefc: warning: --unreproducible-parallel-mesh: the mesh differs from run to run\n";
  Clock mesh_clock;
  opt.progress = [&](const std::string& item, std::size_t e, std::size_t expected) {
    progress.meshing(item, e, expected, mesh_clock.seconds());
  };
  const std::vector<ItemMesh> results = mesh_spec(*loaded.spec, opt);
  progress.stage("mesh", mesh_clock.seconds());
  summary["stages"].push_back({{"stage", "mesh"}, {"seconds", mesh_clock.seconds()}});
  int failed = 0;
  LoadedSpec failures;  // the items that did not mesh, as diagnostics at the items in the spec
  failures.source = loaded.source;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const ItemMesh& m = results[i];
    if (!m.result.status.ok()) {
      ++failed;
      const StatusCode s = m.result.status.code;
      const bool limit = s == StatusCode::triangle_budget || s == StatusCode::time_limit || s == StatusCode::mesh_components;
      const SceneItem& item = loaded.spec->items[i];
      failures.diagnostics.error(limit ? DiagnosticCode::limit : DiagnosticCode::semantic, item.position, item.pointer,
                                 "scene item '" + m.name + "': " + m.result.status.message);
      continue;
    }
    summary["items"].push_back(report_json(m, *loaded.spec));
    meshes.push_back({m.name, m.result.mesh});
  }
  failures.diagnostics.set_file(a.spec);
  print_diagnostics(failures, DiagnosticFormat::text, std::cerr, STDERR_FILENO);
  if (failed) return kInvalid;
  return std::nullopt;
}

TimelineCliArgs timeline_args(const CompileArgs& a) {
  return {a.spec, a.out, a.quality, a.threads, a.time_limit, a.quiet, a.json};
}

int cmd_compile(const CompileArgs& a) {
  if (has_timeline(a.spec)) return timeline_compile(timeline_args(a));  // an animated .glb
  LoadedSpec loaded;
  std::vector<NamedMesh> meshes;
  nlohmann::ordered_json summary;
  QualityPreset preset = QualityPreset::preview;
  Clock total;
  if (auto code = compile_meshes(a, loaded, meshes, summary, preset)) return *code;
  Clock write_clock;
  const GltfOptions gltf = gltf_options_for(*loaded.spec, loaded.hash, preset, !a.parallel_mesher);
  Status s;
  if (std::filesystem::path(a.out).extension() == ".html") {
    // A viewer page around the very .glb, captioned with the spec's name.
    HtmlOptions html;
    html.title = std::filesystem::path(a.spec).stem().string();
    html.generator = gltf.generator;
    s = write_html(meshes, gltf, html, a.out);
  } else {
    s = write_gltf(meshes, gltf, a.out);
  }
  if (!s.ok()) {
    std::cerr << "reefc: error: " << s.message << "\n";
    return kUsage;
  }
  Progress(a.quiet || a.json).stage("write", write_clock.seconds());
  summary["stages"].push_back({{"stage", "write"}, {"seconds", write_clock.seconds()}});
  summary["output"] = a.out;
  summary["quality"] = std::string(preset_name(preset));
  summary["reproducible"] = !a.parallel_mesher;
  summary["seconds"] = total.seconds();
  if (a.json) std::cout << summary.dump(2) << "\n";
  else if (a.report) {
    for (const auto& item : summary["items"]) {
      std::cerr << "reefc: " << item["name"].get<std::string>() << ": " << item["triangles"] << " triangles, "
                << item["components"] << " component(s), genus " << item["genus"] << ", surface error max "
                << item["max_error_relative"].get<double>() * 100 << " % of the diagonal (mean vertex "
                << item["mean_vertex_error"].get<double>() << ")";
      for (const char* kind : {"tentacle_tips_present", "arms_present", "bumps_present"})
        if (item.contains(kind))
          std::cerr << ", " << kind << " " << item[kind]["present"] << "/" << item[kind]["total"];
      std::cerr << "\n";
    }
  }
  return kOk;
}

bool parse_size(const std::string& s, int& w, int& h) {
  const auto x = s.find('x');
  if (x == std::string::npos) return false;
  try {
    w = std::stoi(s.substr(0, x));
    h = std::stoi(s.substr(x + 1));
  } catch (...) {
    return false;
  }
  return w >= 16 && h >= 16 && w <= 8192 && h <= 8192;
}

int cmd_render(const CompileArgs& a, const std::string& from, const std::string& view, const std::string& size, bool sheet,
               const std::string& gif) {
  RenderSettings rs;
  if (!parse_size(size, rs.width, rs.height)) {
    std::cerr << "reefc render: --size must be WxH, each from 16 to 8192, found '" << size << "'\n";
    return kUsage;
  }
  const auto v = view_from_name(view);
  if (!v) {
    std::cerr << "reefc render: unknown view '" << view << "' (expected front, top, side, iso or three_quarter)\n";
    return kUsage;
  }
  rs.view = *v;
  rs.sheet = sheet;
  std::vector<Mesh> meshes;
  if (!from.empty()) {
    std::vector<NamedMesh> read;
    if (Status s = read_gltf(from, read); !s.ok()) {
      std::cerr << "reefc: error: " << s.message << "\n";
      return kUsage;
    }
    for (auto& nm : read) meshes.push_back(std::move(nm.mesh));
  } else {
    if (a.spec.empty()) {
      std::cerr << "reefc render: give a SPEC or --from FILE.glb\n";
      return kUsage;
    }
    if (has_timeline(a.spec)) return timeline_render(timeline_args(a), rs, gif);  // a phase sheet and a GIF
    LoadedSpec loaded;
    std::vector<NamedMesh> named;
    nlohmann::ordered_json summary;
    QualityPreset preset = QualityPreset::preview;
    if (auto code = compile_meshes(a, loaded, named, summary, preset)) return *code;
    for (auto& nm : named) meshes.push_back(std::move(nm.mesh));
  }
  const Image img = render(meshes, rs);
  if (Status s = write_png(img, a.out); !s.ok()) {
    std::cerr << "reefc: error: " << s.message << "\n";
    return kUsage;
  }
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  prepare_heap_for_meshing();
  CLI::App app{"reefc: compiles creature specs (YAML or JSON) into watertight, 2-manifold, coloured glTF."};
  app.set_version_flag("--version", std::string("reefc ") + kReefVersion);
  app.require_subcommand(1);

  CompileArgs ca;
  auto* compile = app.add_subcommand("compile", "Compile a spec to a .glb, .gltf or .html");
  compile->add_option("spec", ca.spec, "The spec file (YAML or JSON)")->required();
  compile->add_option("-o,--output", ca.out, "The output file (.glb, .gltf with a .bin beside it, or .html: a page to look at)")->required();
  compile->add_option("--quality", ca.quality, "Override the spec's mesh preset: draft, preview or final");
  compile->add_option("--time-limit", ca.time_limit, "Give up after this many seconds of meshing")->check(CLI::NonNegativeNumber);
  compile->add_option("--threads", ca.threads, "Scene items meshed at once (default: all cores)");
  compile->add_flag("--unreproducible-parallel-mesh", ca.parallel_mesher,
                    "Mesh each item on every core with Mesh_3's parallel mode: faster, but the output then differs "
                    "from run to run");
  compile->add_flag("--json", ca.json, "Print a machine-readable summary to stdout");
  compile->add_flag("--report", ca.report, "Print the mesh report to stderr");
  compile->add_flag("-q,--quiet", ca.quiet, "No progress output");
  PopulationRequest pop;
  compile->add_option("--seeds", pop.seeds, "Compile once per seed (1-100, 1,5,9, 3-7,20); -o is then a template with {name} and {seed}");
  compile->add_option("--shard", pop.shard, "With --seeds: only the K-th of N shards, K/N (round-robin over the sorted seeds)");
  compile->add_option("--manifest", pop.manifest, "With --seeds: the JSON Lines manifest (default: manifest.jsonl beside the outputs)");

  std::vector<std::string> vfiles;
  std::string vformat = "text";
  bool werror = false;
  auto* validate = app.add_subcommand("validate", "Check specs without compiling them (exit 0 valid, 1 invalid, 2 I/O error)");
  validate->add_option("files", vfiles, "Spec files")->required();
  validate->add_option("--format", vformat,
                       "Diagnostics as text (file:line:col: error: ..., with the source line), json, github, or sarif "
                       "(one SARIF 2.1.0 log for all the files)");
  validate->add_flag("--warnings-as-errors", werror, "Fail on warnings too");

  std::string tspec, tout, tgolden;
  bool tupdate = false;
  auto* tree = app.add_subcommand("tree", "Print the compiled BlobTree as canonical JSON");
  tree->add_option("spec", tspec, "The spec file")->required();
  auto* tree_out = tree->add_option("-o,--output", tout, "Write to a file instead of stdout");
  auto* tree_check = tree->add_option("--check", tgolden,
                                      "Compare with this golden dump: exit 0 on a match, 1 with a diff (or no golden), "
                                      "2 when it cannot be read")
                         ->excludes(tree_out);
  tree->add_flag("--update", tupdate, "With --check: rewrite the golden to the current tree")->needs(tree_check);
  std::optional<long> tframe;
  std::optional<double> ttime;
  tree->add_option("--frame", tframe, "A timeline's frame N, from 0");
  tree->add_option("--time", ttime, "A timeline's frame at T seconds");

  CompileArgs ra;
  std::string from, view = "three_quarter", size = "1024x1024";
  bool sheet = false;
  auto* rend = app.add_subcommand("render", "Render a preview PNG of a spec or of a written .glb");
  rend->add_option("spec", ra.spec, "The spec file");
  rend->add_option("-o,--output", ra.out, "The PNG to write")->required();
  rend->add_option("--from", from, "Render this .glb or .gltf instead of compiling a spec");
  rend->add_option("--view", view, "front, top, side, iso or three_quarter (default)");
  rend->add_option("--size", size, "Image size WxH (default 1024x1024)");
  rend->add_flag("--sheet", sheet, "Four views (front, side, top, iso) in one image");
  std::string gif;
  rend->add_option("--gif", gif, "A timeline's animated preview (default: the output with .gif)");
  rend->add_option("--threads", ra.threads, "Meshes made at once (default: all cores)");
  rend->add_option("--quality", ra.quality, "Mesh preset when compiling a spec");
  rend->add_flag("--unreproducible-parallel-mesh", ra.parallel_mesher,
                 "Mesh on every core with Mesh_3's parallel mode: faster, not reproducible");
  rend->add_flag("-q,--quiet", ra.quiet, "No progress output");

  std::string colour = "auto";
  for (CLI::App* sub : {compile, validate, tree, rend})
    sub->add_option("--color", colour, "Colour text diagnostics: auto (on a terminal, unless NO_COLOR is set), always or never")
        ->check(CLI::IsMember({"auto", "always", "never"}));

  bool markdown = false;
  auto* schema = app.add_subcommand("schema", "Print the spec's JSON Schema");
  schema->add_flag("--markdown", markdown, "Print the readable reference instead");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kUsage;
  }
  colour_mode = colour_mode_from(colour).value_or(ColourMode::automatic);
  try {
    if (*compile && pop.seeds.empty() && pop.shard.empty() && pop.manifest.empty()) return cmd_compile(ca);
    if (*compile) {
      pop.spec = ca.spec, pop.output = ca.out, pop.quality = ca.quality, pop.time_limit = ca.time_limit;
      pop.threads = ca.threads, pop.quiet = ca.quiet, pop.json = ca.json, pop.parallel_mesher = ca.parallel_mesher;
      return run_population(pop);
    }
    if (*validate) return cmd_validate(vfiles, vformat, werror);
    if (*tree) return tframe || ttime ? timeline_tree(tspec, tframe, ttime, tout) : cmd_tree(tspec, tout, tgolden, tupdate);
    if (*rend) return cmd_render(ra, from, view, size, sheet, gif);
    if (*schema) {
      if (markdown) {
        std::cout << schema_reference_markdown();
        return kOk;
      }
      std::cout << schema_text();
      return kOk;
    }
  } catch (const std::exception& e) {
    std::cerr << "reefc: internal error: " << e.what() << "\n";
    return kInvalid;
  }
  return kUsage;
}
