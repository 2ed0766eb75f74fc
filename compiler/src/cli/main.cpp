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
#include "reef/compiler/dump/reference.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/timeline/cli.hpp"
#include "reef/export/gltf.hpp"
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

void print_diagnostics(const Diagnostics& d, DiagnosticFormat format, std::ostream& os) {
  for (const Diagnostic& x : d.list()) os << format_diagnostic(x, format) << "\n";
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
    print_diagnostics(loaded.diagnostics, DiagnosticFormat::text, std::cerr);
    return std::nullopt;
  }
  print_diagnostics(loaded.diagnostics, DiagnosticFormat::text, std::cerr);
  return loaded.io_failed ? kUsage : kInvalid;
}

int cmd_validate(const std::vector<std::string>& files, const std::string& format_name, bool warnings_as_errors) {
  const auto format = format_from(format_name);
  if (!format) {
    std::cerr << "reefc validate: unknown format '" << format_name << "' (expected text, json or github)\n";
    return kUsage;
  }
  int code = kOk;
  for (const std::string& f : files) {
    LoadedSpec loaded = load_spec(f);
    loaded.diagnostics.sort();
    print_diagnostics(loaded.diagnostics, *format, std::cout);
    bool invalid = !loaded.spec;
    if (warnings_as_errors && !loaded.diagnostics.empty()) invalid = true;
    if (loaded.io_failed) code = kUsage;
    else if (invalid && code == kOk) code = kInvalid;
  }
  return code;
}

int cmd_tree(const std::string& path, const std::string& out) {
  LoadedSpec loaded;
  if (auto code = load_or_report(path, loaded)) return *code;
  const std::string dump = dump_tree(*loaded.spec);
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
  for (const ItemMesh& m : results) {
    if (!m.result.status.ok()) {
      ++failed;
      std::cerr << a.spec << ": error: scene item '" << m.name << "': " << m.result.status.message << "\n";
      continue;
    }
    summary["items"].push_back(report_json(m, *loaded.spec));
    meshes.push_back({m.name, m.result.mesh});
  }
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
  const Status s = write_gltf(meshes, gltf_options_for(*loaded.spec, loaded.hash, preset, !a.parallel_mesher), a.out);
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
  auto* compile = app.add_subcommand("compile", "Compile a spec to a .glb or .gltf");
  compile->add_option("spec", ca.spec, "The spec file (YAML or JSON)")->required();
  compile->add_option("-o,--output", ca.out, "The output file (.glb, or .gltf with a .bin beside it)")->required();
  compile->add_option("--quality", ca.quality, "Override the spec's mesh preset: draft, preview or final");
  compile->add_option("--time-limit", ca.time_limit, "Give up after this many seconds of meshing")->check(CLI::NonNegativeNumber);
  compile->add_option("--threads", ca.threads, "Scene items meshed at once (default: all cores)");
  compile->add_flag("--unreproducible-parallel-mesh", ca.parallel_mesher,
                    "Mesh each item on every core with Mesh_3's parallel mode: faster, but the output then differs "
                    "from run to run");
  compile->add_flag("--json", ca.json, "Print a machine-readable summary to stdout");
  compile->add_flag("--report", ca.report, "Print the mesh report to stderr");
  compile->add_flag("-q,--quiet", ca.quiet, "No progress output");

  std::vector<std::string> vfiles;
  std::string vformat = "text";
  bool werror = false;
  auto* validate = app.add_subcommand("validate", "Check specs without compiling them (exit 0 valid, 1 invalid, 2 I/O error)");
  validate->add_option("files", vfiles, "Spec files")->required();
  validate->add_option("--format", vformat, "Diagnostics as text (file:line:col: error: ...), json or github");
  validate->add_flag("--warnings-as-errors", werror, "Fail on warnings too");

  std::string tspec, tout;
  auto* tree = app.add_subcommand("tree", "Print the compiled BlobTree as canonical JSON");
  tree->add_option("spec", tspec, "The spec file")->required();
  tree->add_option("-o,--output", tout, "Write to a file instead of stdout");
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

  bool markdown = false;
  auto* schema = app.add_subcommand("schema", "Print the spec's JSON Schema");
  schema->add_flag("--markdown", markdown, "Print the readable reference instead");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kUsage;
  }
  try {
    if (*compile) return cmd_compile(ca);
    if (*validate) return cmd_validate(vfiles, vformat, werror);
    if (*tree) return tframe || ttime ? timeline_tree(tspec, tframe, ttime, tout) : cmd_tree(tspec, tout);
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
