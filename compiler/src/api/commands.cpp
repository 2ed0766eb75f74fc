// reefc's commands: load, check, mesh and write, with reefc's messages and exit codes.
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <tuple>
#include <iostream>
#include <nlohmann/json.hpp>

#include "reef/compiler/api.hpp"
#include "reef/compiler/api/console.hpp"
#include "reef/compiler/api/pipeline.hpp"
#include "reef/compiler/api/report.hpp"
#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/dump/golden.hpp"
#include "reef/compiler/dump/reference.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/dump/tree_lines.hpp"
#include "reef/compiler/source/input.hpp"
#include "reef/compiler/source/sarif.hpp"
#include "reef/compiler/timeline/cli.hpp"
#include "reef/io/atomic_file.hpp"
#include "reef/compiler/source/input.hpp"
#include "reef/compiler/source/reader.hpp"
#include "reef/mesh/heap.hpp"
#include "reef/render/render.hpp"

namespace reef::compiler {

namespace {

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
void report_failures(const std::string& spec, const LoadedSpec& loaded, const Built& built, ColourMode colour) {
  print_diagnostics(item_failures(spec, loaded, built), DiagnosticFormat::text, colour, std::cerr, STDERR_FILENO);
}

std::optional<ExitCode> quality_of(const std::string& name, std::optional<QualityPreset>& quality) {
  if (name.empty()) return std::nullopt;
  std::string error;
  quality = parse_quality(name, error);
  if (!quality) return refuse(error);
  return std::nullopt;
}

// --frame or --time: the timeline's one frame lowered in place of the spec, a static scene from then on.
std::optional<ExitCode> keep_one_frame(const CompileRequest& a, LoadedSpec& loaded) {
  if (!loaded.timeline) return refuse("--frame and --time need a spec with a timeline: " + a.spec + " has none");
  std::string error;
  const std::optional<double> t = frame_time(*loaded.timeline, a.frame, a.time, error);
  if (!t) return refuse(error);
  Diagnostics d;
  std::optional<CompiledSpec> frame = lower_frame(*loaded.document, *loaded.timeline, *t, d);
  d.set_file(a.spec);
  LoadedSpec shown;
  shown.source = loaded.source;
  shown.diagnostics = d;
  print_diagnostics(shown, DiagnosticFormat::text, colour_of(a.colour), std::cerr, STDERR_FILENO);
  if (!frame) return ExitCode::invalid;
  loaded.spec = std::move(frame);
  loaded.timeline.reset();
  return std::nullopt;
}

// --shard K/N without --seeds: a static scene's share of items, to a .glb part for merge.
std::optional<ExitCode> check_shard(const CompileRequest& a, const Writer& writer) {
  if (a.shard.empty()) return std::nullopt;
  std::string error;
  if (!parse_shard(a.shard, error)) return refuse(error);
  if (writer.extension != ".glb") return refuse("--shard writes a .glb part (reefc merge then writes the whole), found '" + a.output + "'");
  if (a.frame || a.time) return refuse("--shard shares out a static scene's items: not with --frame or --time");
  if (a.parallel_mesher) return refuse("--shard does not go with --unreproducible-parallel-mesh: merged parts must give the very bytes of one run");
  if (const SourceRead read = read_source(a.spec, ReaderLimits{}.max_bytes); read.text && has_timeline_text(*read.text, a.spec))
    return refuse("--shard shares out a static scene's items; " + a.spec + " has a timeline");
  return std::nullopt;
}

// After loading, before meshing: a shard that would get no mesh.
std::optional<ExitCode> check_shard_count(const CompileRequest& a, const LoadedSpec& loaded) {
  if (a.shard.empty() || a.seeds || !loaded.spec) return std::nullopt;
  std::string error;
  const std::optional<Shard> shard = parse_shard(a.shard, error);
  const std::size_t meshes = distinct_meshes(*loaded.spec);
  if (shard && shard->count > meshes)
    return refuse("--shard " + a.shard + ": " + a.spec + " makes " + std::to_string(meshes) + " distinct mesh" + (meshes == 1 ? "" : "es") +
                  ", too few for " + std::to_string(shard->count) + " shards (at most " + std::to_string(meshes) + ")");
  return std::nullopt;
}

// Loads and meshes one spec (static or a timeline); the exit code when that failed.
std::optional<ExitCode> load_and_mesh(const CompileRequest& a, const MeshStep& step, const Writer* writer,
                                      LoadedSpec& loaded, Built& built, nlohmann::ordered_json& summary) {
  const ColourMode colour = colour_of(a.colour);
  const Progress progress(step.quiet);
  Clock clock;
  loaded = load_spec(a.spec, {}, a.threads);
  print_diagnostics(loaded, DiagnosticFormat::text, colour, std::cerr, STDERR_FILENO);
  if (!loaded.spec) return loaded.io_failed ? ExitCode::usage : ExitCode::invalid;
  if (a.frame || a.time)
    if (auto code = keep_one_frame(a, loaded)) return code;
  if (auto code = check_shard_count(a, loaded)) return code;
  if (writer)
    if (const std::string why = cannot_carry(*writer, loaded, a.parallel_mesher); !why.empty()) return refuse(why);
  summary["stages"].push_back({{"stage", "load"}, {"seconds", clock.seconds()}});
  progress.stage("load", clock.seconds());
  if (a.parallel_mesher && !a.quiet)
    std::cerr << "reefc: warning: --unreproducible-parallel-mesh: the mesh differs from run to run\n";
  Clock mesh_clock;
  built = mesh_loaded(loaded, a.spec, step);
  if (built.stream && !built.stream->status().ok()) return io_error(built.stream->status());
  progress.stage("mesh", mesh_clock.seconds());
  summary["stages"].push_back({{"stage", "mesh"}, {"seconds", mesh_clock.seconds()}});
  if (loaded.timeline) {
    if (built.status.ok()) return std::nullopt;
    std::cerr << printable(a.spec) << ": error: " << printable(built.status.message) << "\n";
    return ExitCode::invalid;
  }
  for (std::optional<nlohmann::ordered_json>& j : built.reports)
    if (j) summary["items"].push_back(std::move(*j));
  report_failures(a.spec, loaded, built, colour);
  if (!built.status.ok()) return ExitCode::invalid;
  return std::nullopt;
}

void add_timeline_summary(nlohmann::ordered_json& j, const TimelineResult& result, std::size_t bytes) {
  j["frames"] = result.frames;
  j["item_frames"] = result.item_frames;
  j["meshes"] = result.meshed;
  j["reused_share"] = result.reused_share();
  j["lower_seconds"] = result.lower_seconds;
  j["mesh_seconds"] = result.mesh_seconds;
  j["bytes"] = bytes;
  for (const AnimationClip& c : result.book.clips)
    j["animations"].push_back({{"name", c.name}, {"first_frame", c.first}, {"last_frame", c.last}});
}

// Everything refused before loading: the quality, the writer, the destination.
std::optional<ExitCode> check_compile(const CompileRequest& a, std::optional<QualityPreset>& quality, const Writer*& writer) {
  if (auto code = quality_of(a.quality, quality)) return code;
  if (!a.manifest.empty()) return refuse("--manifest needs --seeds");
  std::string error;
  writer = choose_writer(a.output, a.format, error);
  if (!writer) return refuse(error);
  if (auto code = check_shard(a, *writer)) return code;
  if (a.output == "-" && a.json) return refuse("--json prints to stdout, where -o - writes the file");
  // Bounded like every read of a spec; a read that fails is left to the load to report.
  if (const SourceRead read = read_source(a.spec, ReaderLimits{}.max_bytes); read.text && !a.frame && !a.time)
    if (const std::string why = cannot_carry_text(*writer, *read.text, a.spec); !why.empty()) return refuse(why);
  if (a.output == "-") return std::nullopt;
  // A .gltf's .bin goes into the same folder: one check covers both.
  if (const std::string why = unwritable(a.output); !why.empty()) return refuse(why);
  return std::nullopt;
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
  ReaderLimits limits;
  limits.max_diagnostics = r.max_diagnostics;
  for (const std::string& f : r.files) {
    LoadedSpec loaded = load_spec(f, limits);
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

// The form a tree goes out in: a file is what its name says (.jsonl lines, .json JSON).
std::optional<bool> tree_as_lines(const TreeRequest& r, std::string& error) {
  const std::string& file = !r.golden.empty() ? r.golden : r.output == "-" ? std::string() : r.output;
  const std::string ext = std::filesystem::path(file).extension().string();
  const std::optional<bool> named = ext == ".jsonl" ? std::optional(true) : ext == ".json" ? std::optional(false) : std::nullopt;
  if (!r.format.empty() && r.format != "json" && r.format != "lines") {
    error = "unknown format '" + printable(r.format) + "' (expected json or lines)";
    return std::nullopt;
  }
  const bool lines = r.format.empty() ? named.value_or(!r.golden.empty() && is_lines_golden(r.golden)) : r.format == "lines";
  if ((named && *named != lines) || (!r.golden.empty() && lines != is_lines_golden(r.golden))) {
    error = "--format " + r.format + " cannot go in " + printable(file) + " (a .jsonl file holds lines, a .json file JSON)";
    return std::nullopt;
  }
  return lines;
}

ExitCode run_tree(const TreeRequest& r) {
  std::string error;
  const std::optional<bool> lines = tree_as_lines(r, error);
  if (!lines) return refuse(error);
  if (r.frame || r.time)
    return static_cast<ExitCode>(timeline_tree(r.spec, r.frame, r.time, r.output, r.colour, *lines, r.golden, r.update));
  LoadedSpec loaded;
  if (auto code = load_or_report(r.spec, colour_of(r.colour), loaded)) return *code;
  const std::string dump = dump_tree(*loaded.spec);
  if (!r.golden.empty()) {
    GoldenCheck how;
    how.update = r.update;
    return static_cast<ExitCode>(check_golden(dump, r.spec, r.golden, how, std::cout, std::cerr));
  }
  const std::string text = *lines ? tree_lines(nlohmann::json::parse(dump)) : dump;
  if (!r.output.empty() && r.output != "-") return write_text(r.output, text);
  std::cout << text;
  return ExitCode::ok;
}

ExitCode run_compile(const CompileRequest& a) {
  if (a.seeds) return run_population(a);
  std::optional<QualityPreset> quality;
  const Writer* writer = nullptr;
  if (auto code = check_compile(a, quality, writer)) return *code;
  LoadedSpec loaded;
  Built built;
  nlohmann::ordered_json summary;
  MeshStep step = mesh_step(a, quality);
  if (writer->streams) step.stream_to = a.output;
  Clock total;
  if (auto code = load_and_mesh(a, step, writer, loaded, built, summary)) return *code;
  Clock write_clock;
  std::vector<FileBytes> files;
  if (built.stream) {
    if (const Status s = built.stream->finish(); !s.ok()) return io_error(s);
  } else {
    files = writer->encode(built.scene(), a.output);
    if (const Status s = write_files(files, a.output == "-"); !s.ok()) return io_error(s);
  }
  Progress(step.quiet).stage("write", write_clock.seconds());
  summary["stages"].push_back({{"stage", "write"}, {"seconds", write_clock.seconds()}});
  add_output(summary, a.output, built.preset);
  if (!built.timeline) summary["most_meshes_held"] = built.most_meshes_held;
  if (built.timeline) add_timeline_summary(summary, *built.timeline, files.back().bytes.size());
  summary["reproducible"] = !a.parallel_mesher;
  summary["seconds"] = total.seconds();
  if (a.json) std::cout << summary.dump(2) << "\n";
  else if (a.report) print_text_report(summary, std::cerr);
  return ExitCode::ok;
}

namespace {

bool has_extension(const std::string& path, std::string_view ext) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e == ext;
}

// Everything `render` refuses before any work; fills the settings.
std::optional<ExitCode> check_render(const RenderRequest& r, RenderSettings& rs, std::optional<QualityPreset>& quality) {
  std::string error;
  const auto size = parse_image_size(r.size, error);
  if (!size) return refuse(error);
  std::tie(rs.width, rs.height) = *size;
  const auto v = view_from_name(r.view);
  if (!v) return refuse("unknown view '" + r.view + "' (expected front, top, side, iso or three_quarter)");
  rs.view = *v;
  rs.sheet = r.sheet;
  if (auto code = quality_of(r.compile.quality, quality)) return code;
  if (!has_extension(r.compile.output, ".png")) return refuse("render writes a .png, found '" + r.compile.output + "'");
  if (!r.gif.empty() && !has_extension(r.gif, ".gif")) return refuse("--gif writes a .gif, found '" + r.gif + "'");
  for (const std::string& out : {r.compile.output, r.gif})
    if (const std::string why = out.empty() ? "" : unwritable(out); !why.empty()) return refuse(why);
  if (r.from.empty() && r.compile.spec.empty()) return refuse("give a SPEC or --from FILE.glb");
  return std::nullopt;
}

}  // namespace

ExitCode run_render(const RenderRequest& r) {
  const CompileRequest& a = r.compile;
  RenderSettings rs;
  std::optional<QualityPreset> quality;
  if (auto code = check_render(r, rs, quality)) return *code;
  std::vector<Mesh> meshes;
  if (!r.from.empty()) {
    std::vector<NamedMesh> read;
    if (Status s = read_gltf(r.from, read); !s.ok()) return io_error(s);
    for (auto& nm : read) meshes.push_back(std::move(nm.mesh));
  } else {
    LoadedSpec loaded;
    Built built;
    nlohmann::ordered_json summary;
    if (auto code = load_and_mesh(a, mesh_step(a, quality), nullptr, loaded, built, summary)) return *code;
    if (built.timeline) return static_cast<ExitCode>(timeline_render(loaded, *built.timeline, rs, a.output, r.gif, a.quiet));
    for (std::size_t i = 0; i < built.items.size(); ++i) meshes.push_back(placed_mesh(built.items, i));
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
