// reefc's commands: load, check, mesh and write, with reefc's messages and exit codes.
#include <unistd.h>

#include <filesystem>
#include <tuple>
#include <iostream>
#include <nlohmann/json.hpp>

#include "reef/compiler/api.hpp"
#include "reef/compiler/api/console.hpp"
#include "reef/compiler/api/report.hpp"
#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/dump/golden.hpp"
#include "reef/compiler/dump/reference.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/source/input.hpp"
#include "reef/compiler/source/sarif.hpp"
#include "reef/compiler/timeline/cli.hpp"
#include "reef/export/html.hpp"
#include "reef/io/atomic_file.hpp"
#include "reef/mesh/heap.hpp"
#include "reef/render/render.hpp"

namespace reef::compiler {

namespace {

ColourMode colour_of(const std::string& name) { return colour_mode_from(name).value_or(ColourMode::automatic); }

std::optional<DiagnosticFormat> format_from(const std::string& s) {
  if (s == "text") return DiagnosticFormat::text;
  if (s == "json") return DiagnosticFormat::json;
  if (s == "github") return DiagnosticFormat::github;
  return std::nullopt;
}

// Loads a spec and reports its diagnostics; the exit code when it failed.
std::optional<ExitCode> load_or_report(const std::string& path, ColourMode colour, LoadedSpec& loaded) {
  loaded = load_spec(path);
  print_diagnostics(loaded, DiagnosticFormat::text, colour, std::cerr, STDERR_FILENO);
  if (loaded.spec) return std::nullopt;
  return loaded.io_failed ? ExitCode::usage : ExitCode::invalid;
}

ExitCode write_text(const std::string& path, const std::string& text) {
  const Status s = write_file_atomically(path, std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()));
  if (s.ok()) return ExitCode::ok;
  std::cerr << "reefc: error: " << printable(s.message) << "\n";
  return ExitCode::usage;
}

ExitCode io_error(const Status& s) {
  std::cerr << "reefc: error: " << printable(s.message) << "\n";
  return ExitCode::usage;
}

// The items that did not mesh, as diagnostics at the items in the spec.
void report_failures(const CompileRequest& a, const LoadedSpec& loaded, const std::vector<ItemMesh>& results,
                     ColourMode colour) {
  LoadedSpec failures;
  failures.source = loaded.source;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const ItemMesh& m = results[i];
    if (m.result.status.ok()) continue;
    const StatusCode s = m.result.status.code;
    const bool limit = s == StatusCode::triangle_budget || s == StatusCode::time_limit || s == StatusCode::mesh_components;
    const SceneItem& item = loaded.spec->items[i];
    failures.diagnostics.error(limit ? DiagnosticCode::limit : DiagnosticCode::semantic, item.position, item.pointer,
                               "scene item '" + m.name + "': " + m.result.status.message);
  }
  failures.diagnostics.set_file(a.spec);
  print_diagnostics(failures, DiagnosticFormat::text, colour, std::cerr, STDERR_FILENO);
}

CompileOptions compile_options(const CompileRequest& a, const Progress& progress, const Clock& mesh_clock) {
  CompileOptions opt;
  opt.time_limit_seconds = a.time_limit;
  opt.threads = a.threads;
  opt.parallel_mesher = a.parallel_mesher;
  opt.progress = [&progress, &mesh_clock](const std::string& item, std::size_t e, std::size_t expected) {
    progress.meshing(item, e, expected, mesh_clock.seconds());
  };
  return opt;
}

// Compiles a spec to meshes; fills `meshes` or returns an exit code.
std::optional<ExitCode> compile_meshes(const CompileRequest& a, LoadedSpec& loaded, std::vector<NamedMesh>& meshes,
                                       nlohmann::ordered_json& summary, QualityPreset& preset) {
  const ColourMode colour = colour_of(a.colour);
  const Progress progress(a.quiet || a.json);
  Clock clock;
  if (auto code = load_or_report(a.spec, colour, loaded)) return code;
  summary["stages"].push_back({{"stage", "load"}, {"seconds", clock.seconds()}});
  progress.stage("load", clock.seconds());
  Clock mesh_clock;
  CompileOptions opt = compile_options(a, progress, mesh_clock);
  if (!a.quality.empty()) {
    std::string error;
    opt.quality = parse_quality(a.quality, error);
    if (!opt.quality) {
      std::cerr << "reefc: " << printable(error) << "\n";
      return ExitCode::usage;
    }
  }
  preset = opt.quality.value_or(loaded.spec->preset);
  if (a.parallel_mesher && !a.quiet)
    std::cerr << "reefc: warning: --unreproducible-parallel-mesh: the mesh differs from run to run\n";
  mesh_clock = Clock{};
  const std::vector<ItemMesh> results = mesh_spec(*loaded.spec, opt);
  progress.stage("mesh", mesh_clock.seconds());
  summary["stages"].push_back({{"stage", "mesh"}, {"seconds", mesh_clock.seconds()}});
  bool failed = false;
  for (const ItemMesh& m : results) {
    if (!m.result.status.ok()) {
      failed = true;
      continue;
    }
    summary["items"].push_back(item_report(m, *loaded.spec));
    meshes.push_back({m.name, m.result.mesh});
  }
  report_failures(a, loaded, results, colour);
  if (failed) return ExitCode::invalid;
  return std::nullopt;
}

TimelineCliArgs timeline_args(const CompileRequest& a) {
  return {a.spec, a.output, a.quality, a.threads, a.time_limit, a.quiet, a.json, a.colour};
}

Status write_meshes(const CompileRequest& a, const LoadedSpec& loaded, const std::vector<NamedMesh>& meshes,
                    QualityPreset preset) {
  const GltfOptions gltf = gltf_options_for(*loaded.spec, loaded.hash, preset, !a.parallel_mesher);
  if (std::filesystem::path(a.output).extension() != ".html") return write_gltf(meshes, gltf, a.output);
  // A viewer page around the very .glb, captioned with the spec's name.
  HtmlOptions html;
  html.title = std::filesystem::path(a.spec).stem().string();
  html.generator = gltf.generator;
  return write_html(meshes, gltf, html, a.output);
}

}  // namespace

void prepare_program() { prepare_heap_for_meshing(); }

std::optional<QualityPreset> parse_quality(const std::string& name, std::string& error) {
  const auto q = preset_from_name(name);
  if (!q) error = "unknown quality '" + name + "' (expected draft, preview or final)";
  return q;
}

std::optional<std::pair<int, int>> parse_image_size(const std::string& s, std::string& error) {
  error = "--size must be WxH, each from 16 to 8192, found '" + s + "'";
  const auto x = s.find('x');
  if (x == std::string::npos) return std::nullopt;
  int w = 0, h = 0;
  try {
    w = std::stoi(s.substr(0, x));
    h = std::stoi(s.substr(x + 1));
  } catch (...) {
    return std::nullopt;
  }
  if (w < 16 || h < 16 || w > 8192 || h > 8192) return std::nullopt;
  error.clear();
  return std::pair{w, h};
}

ExitCode run_validate(const ValidateRequest& r) {
  const bool sarif = r.format == "sarif";  // one log for all the files, printed at the end
  const auto format = format_from(r.format);
  if (!format && !sarif) {
    std::cerr << "reefc validate: unknown format '" << printable(r.format) << "' (expected text, json, github or sarif)\n";
    return ExitCode::usage;
  }
  ExitCode code = ExitCode::ok;
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> texts;  // the SARIF log's sources view these
  texts.reserve(r.files.size());
  SourceTexts sources;
  for (const std::string& f : r.files) {
    LoadedSpec loaded = load_spec(f);
    loaded.diagnostics.sort();
    if (!sarif) print_diagnostics(loaded, *format, colour_of(r.colour), std::cout, STDOUT_FILENO);
    const bool invalid = !loaded.spec || (r.warnings_as_errors && !loaded.diagnostics.empty());
    if (loaded.io_failed) code = ExitCode::usage;
    else if (invalid && code == ExitCode::ok) code = ExitCode::invalid;
    if (!sarif) continue;
    diagnostics.insert(diagnostics.end(), loaded.diagnostics.list().begin(), loaded.diagnostics.list().end());
    sources.emplace(source_name(f), texts.emplace_back(std::move(loaded.source)));  // keyed as the diagnostics name it
  }
  if (sarif) std::cout << format_sarif(diagnostics, sources, kReefVersion) << "\n";
  return code;
}

ExitCode run_tree(const TreeRequest& r) {
  if (r.frame || r.time) return static_cast<ExitCode>(timeline_tree(r.spec, r.frame, r.time, r.output, r.colour));
  LoadedSpec loaded;
  if (auto code = load_or_report(r.spec, colour_of(r.colour), loaded)) return *code;
  const std::string dump = dump_tree(*loaded.spec);
  if (!r.golden.empty()) return static_cast<ExitCode>(check_golden(dump, r.spec, r.golden, r.update, std::cout, std::cerr));
  if (!r.output.empty() && r.output != "-") return write_text(r.output, dump);
  std::cout << dump;
  return ExitCode::ok;
}

ExitCode run_compile(const CompileRequest& a) {
  if (has_timeline(a.spec)) return static_cast<ExitCode>(timeline_compile(timeline_args(a)));  // an animated .glb
  LoadedSpec loaded;
  std::vector<NamedMesh> meshes;
  nlohmann::ordered_json summary;
  QualityPreset preset = QualityPreset::preview;
  Clock total;
  if (auto code = compile_meshes(a, loaded, meshes, summary, preset)) return *code;
  Clock write_clock;
  if (const Status s = write_meshes(a, loaded, meshes, preset); !s.ok()) return io_error(s);
  Progress(a.quiet || a.json).stage("write", write_clock.seconds());
  summary["stages"].push_back({{"stage", "write"}, {"seconds", write_clock.seconds()}});
  add_output(summary, a.output, preset);
  summary["reproducible"] = !a.parallel_mesher;
  summary["seconds"] = total.seconds();
  if (a.json) std::cout << summary.dump(2) << "\n";
  else if (a.report) print_text_report(summary, std::cerr);
  return ExitCode::ok;
}

ExitCode run_render(const RenderRequest& r) {
  const CompileRequest& a = r.compile;
  RenderSettings rs;
  std::string error;
  const auto size = parse_image_size(r.size, error);
  if (!size) {
    std::cerr << "reefc render: " << printable(error) << "\n";
    return ExitCode::usage;
  }
  std::tie(rs.width, rs.height) = *size;
  const auto v = view_from_name(r.view);
  if (!v) {
    std::cerr << "reefc render: unknown view '" << printable(r.view) << "' (expected front, top, side, iso or three_quarter)\n";
    return ExitCode::usage;
  }
  rs.view = *v;
  rs.sheet = r.sheet;
  std::vector<Mesh> meshes;
  if (!r.from.empty()) {
    std::vector<NamedMesh> read;
    if (Status s = read_gltf(r.from, read); !s.ok()) return io_error(s);
    for (auto& nm : read) meshes.push_back(std::move(nm.mesh));
  } else {
    if (a.spec.empty()) {
      std::cerr << "reefc render: give a SPEC or --from FILE.glb\n";
      return ExitCode::usage;
    }
    if (has_timeline(a.spec)) return static_cast<ExitCode>(timeline_render(timeline_args(a), rs, r.gif));  // a phase sheet and a GIF
    LoadedSpec loaded;
    std::vector<NamedMesh> named;
    nlohmann::ordered_json summary;
    QualityPreset preset = QualityPreset::preview;
    if (auto code = compile_meshes(a, loaded, named, summary, preset)) return *code;
    for (auto& nm : named) meshes.push_back(std::move(nm.mesh));
  }
  if (Status s = write_png(render(meshes, rs), a.output); !s.ok()) return io_error(s);
  return ExitCode::ok;
}

ExitCode run_schema(bool markdown) {
  if (markdown) std::cout << schema_reference_markdown();
  else std::cout << schema_text();
  return ExitCode::ok;
}

ExitCode run_guarded(const std::function<ExitCode()>& command, std::ostream& err) {
  std::string what;
  try {
    return command();
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
    what = "an exception of unknown type";
  }
  err << "reefc: internal error: " << what << "\n"
      << "reefc: this is a bug in Reef " << kReefVersion << ", not in the spec: please report it with the spec and the "
      << "command line that show it\n";
  return ExitCode::internal;
}

}  // namespace reef::compiler
