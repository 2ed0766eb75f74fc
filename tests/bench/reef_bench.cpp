// Reef's benchmarks: each stage of the pipeline on the 72-tentacle anemone. Speed is
// measured here, never asserted by a test. Run with tests/bench/run.sh.
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "reef/attr/random.hpp"
#include "reef/compiler/api/pipeline.hpp"
#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/compile.hpp"
#include "reef/compiler/lsp/server.hpp"
#include "reef/compiler/lsp/transport.hpp"
#include "reef/compiler/source/reader.hpp"
#include "reef/compiler/timeline/frames.hpp"
#include "reef/eval/evaluate.hpp"
#include "reef/eval/flat_field.hpp"
#include "reef/export/gltf.hpp"
#include "reef/io/read_file.hpp"
#include "reef/mesh/heap.hpp"
#include "support/paths.hpp"

namespace {

using namespace reef;
using namespace reef::compiler;

std::string example_text(const std::string& name = "stomphia_coccinea_72.yaml") {
  return read_file(std::string(REEF_SOURCE_DIR) + "/examples/" + name).value_or("");
}

const CompiledSpec& anemone() {
  static const CompiledSpec spec = *load_spec_text(example_text(), "bench.yaml").spec;
  return spec;
}

// Query points inside the anemone's bounds, fixed so every run sees the same ones.
const std::vector<vec3>& queries() {
  static const std::vector<vec3> pts = [] {
    const Box b = anemone().tree.bounds();
    Pcg32 rng(99);
    std::vector<vec3> out(4096);
    for (vec3& p : out) p = {rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y), rng.uniform(b.lo.z, b.hi.z)};
    return out;
  }();
  return pts;
}

void BM_ParseValidate(benchmark::State& state) {
  const std::string text = example_text();
  for (auto _ : state) {
    Diagnostics d;
    auto doc = read_document(text, "bench.yaml", d);
    benchmark::DoNotOptimize(validate_against_schema(*doc, d));
  }
}
BENCHMARK(BM_ParseValidate)->Unit(benchmark::kMicrosecond);

// The star's spec, whose part of the schema the anemone's third pass left as it was: a
// comparison across that change measures the reader and validator, not a larger schema.
void BM_ParseValidateStar(benchmark::State& state) {
  const std::string text = example_text("dermasterias_imbricata.yaml");
  for (auto _ : state) {
    Diagnostics d;
    auto doc = read_document(text, "bench.yaml", d);
    benchmark::DoNotOptimize(validate_against_schema(*doc, d));
  }
}
BENCHMARK(BM_ParseValidateStar)->Unit(benchmark::kMicrosecond);

void BM_CompileTree(benchmark::State& state) {
  const std::string text = example_text();
  for (auto _ : state) benchmark::DoNotOptimize(load_spec_text(text, "bench.yaml").spec->tree.size());
}
BENCHMARK(BM_CompileTree)->Unit(benchmark::kMillisecond);

template <typename F>
void field_loop(benchmark::State& state, F&& f) {
  const auto& pts = queries();
  std::size_t i = 0;
  double sum = 0;
  for (auto _ : state) {
    sum += f(pts[i++ & 4095]);
  }
  benchmark::DoNotOptimize(sum);
  state.counters["ns_per_eval"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Naive: every node of the flat form visited, no bounds test and no grid.
void BM_FieldNaive(benchmark::State& state) {
  FlatFieldSettings s;
  s.cull = false;
  s.grids = false;
  const FlatField f(anemone().tree, anemone().items[0].root, s);
  field_loop(state, [&](vec3 p) { return f.value(p); });
}
BENCHMARK(BM_FieldNaive);

// The tree walked directly, with its bounds culling: the first implementation.
void BM_FieldTreeCulled(benchmark::State& state) {
  const Tree& t = anemone().tree;
  const NodeId root = anemone().items[0].root;
  field_loop(state, [&](vec3 p) { return evaluate(t, root, p).value; });
}
BENCHMARK(BM_FieldTreeCulled);

// Accelerated: flat form, culled, grids on wide blends; value only, as the mesher asks.
void BM_FieldAccelerated(benchmark::State& state) {
  const FlatField f(anemone().tree, anemone().items[0].root);
  field_loop(state, [&](vec3 p) { return f.value(p); });
}
BENCHMARK(BM_FieldAccelerated);

// Where the mesher asks: points near the surface (the preview mesh's vertices, moved by up
// to 2% of the diagonal), where many primitives overlap and few are culled.
const std::vector<vec3>& near_surface() {
  static const std::vector<vec3> pts = [] {
    MeshOptions o;
    o.quality = quality_for(QualityPreset::preview);
    const MeshResult r = mesh_tree(anemone().tree, anemone().items[0].root, o);
    const double d = 0.02 * anemone().tree.bounds().diagonal();
    Pcg32 rng(7);
    std::vector<vec3> out(4096);
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = r.mesh.positions[(i * 7919) % r.mesh.positions.size()] +
               vec3{rng.uniform(-d, d), rng.uniform(-d, d), rng.uniform(-d, d)};
    return out;
  }();
  return pts;
}

void BM_FieldAcceleratedNearSurface(benchmark::State& state) {
  const FlatField f(anemone().tree, anemone().items[0].root);
  const auto& pts = near_surface();
  std::size_t i = 0;
  double sum = 0;
  for (auto _ : state) sum += f.value(pts[i++ & 4095]);
  benchmark::DoNotOptimize(sum);
  state.counters["ns_per_eval"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FieldAcceleratedNearSurface);

void BM_FieldAcceleratedGradient(benchmark::State& state) {
  const FlatField f(anemone().tree, anemone().items[0].root);
  field_loop(state, [&](vec3 p) { return f.sample(p).value; });
}
BENCHMARK(BM_FieldAcceleratedGradient);

// The meshing levers one by one, each configuration adding one to the last:
//   0 before: CGAL's bisection, no value cache, values from the full field sample
//   1 + the Illinois intersection search
//   2 + the value cache
//   3 + the value-only field walk: what reefc runs
void BM_Mesh(benchmark::State& state) {
  const auto preset = static_cast<QualityPreset>(state.range(0));
  const int levers = static_cast<int>(state.range(1));
  MeshOptions o;
  o.quality = quality_for(preset);
  o.oracle = levers >= 1 ? IntersectionOracle::illinois : IntersectionOracle::bisection;
  o.cache_values = levers >= 2;
  o.value_only = levers >= 3;
  o.quality.defer_manifold = levers >= 4;  // the final preset's choice; draft and preview leave it off
  o.parallel_mesher = levers >= 5;  // not reproducible: only to measure what it would give
  MeshResult r;
  for (auto _ : state) {
    r = mesh_tree(anemone().tree, anemone().items[0].root, o);
    benchmark::DoNotOptimize(r.mesh.triangles.size());
  }
  static const char* names[] = {"before",          "+illinois",     "+cache", "+value_only",
                                "+defer_manifold", "+parallel_unreproducible"};
  state.SetLabel(std::string(preset_name(preset)) + " " + names[levers]);
  state.counters["triangles"] = double(r.mesh.triangles.size());
  state.counters["evals_per_triangle"] = double(r.report.field_evaluations) / double(std::max<std::size_t>(1, r.mesh.triangles.size()));
  state.counters["max_error_rel"] = r.report.fidelity.max_relative();
}
BENCHMARK(BM_Mesh)
    ->ArgsProduct({{0, 1, 2}, {0, 1, 2, 3, 4, 5}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()  // the parallel lever works on every core
    ->Iterations(1);

void BM_Pipeline(benchmark::State& state) {
  const std::string text = example_text();
  const auto preset = static_cast<QualityPreset>(state.range(0));
  std::size_t bytes = 0, triangles = 0;
  double error = 0;
  for (auto _ : state) {
    const LoadedSpec loaded = load_spec_text(text, "bench.yaml");
    CompileOptions opt;
    opt.quality = preset;
    const auto meshes = mesh_spec(*loaded.spec, opt);
    std::vector<NamedMesh> named;
    for (const auto& m : meshes) named.push_back({m.name, m.result.mesh});
    bytes = encode_gltf(named, gltf_options_for(*loaded.spec, loaded.hash, preset), true).main.size();
    triangles = meshes[0].result.mesh.triangles.size();
    error = meshes[0].result.report.fidelity.max_relative();
  }
  state.SetLabel(std::string(preset_name(preset)));
  state.counters["glb_bytes"] = double(bytes);
  state.counters["triangles"] = double(triangles);
  state.counters["max_error_rel"] = error;
}
BENCHMARK(BM_Pipeline)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

// The escape-response timeline (examples/escape_response.yaml) at preview on 1 and 2
// threads: frames per second, distinct meshes, the share of item-frames reused.
void BM_Timeline(benchmark::State& state) {
  const std::string text = example_text("escape_response.yaml");
  const auto threads = static_cast<unsigned>(state.range(0));
  TimelineResult r;
  std::size_t bytes = 0;
  double whole = 0, load = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const LoadedSpec loaded = load_spec_text(text, "escape_response.yaml", {}, threads);
    load = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    TimelineOptions opt;
    opt.quality = QualityPreset::preview;
    opt.threads = threads;
    r = mesh_timeline(loaded, opt);
    GltfOptions go = gltf_options_for(*loaded.spec, loaded.hash, QualityPreset::preview);
    go.quantise = true;  // as reefc compile writes a timeline
    bytes = encode_animated_glb(r.book, go).size();
    whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.SetLabel("preview, " + std::to_string(threads) + " thread(s)");
  state.counters["frames"] = double(r.frames);
  state.counters["meshes"] = double(r.meshed);
  state.counters["reused_share"] = r.reused_share();
  // The whole timeline (load with every frame lowered, meshes, the .glb) and its parts.
  state.counters["frames_per_s"] = whole > 0 ? double(r.frames) / whole : 0.0;
  state.counters["mesh_frames_per_s"] = r.mesh_seconds > 0 ? double(r.frames) / r.mesh_seconds : 0.0;
  state.counters["load_s"] = load;
  state.counters["mesh_s"] = r.mesh_seconds;
  state.counters["rest_s"] = whole - load - r.mesh_seconds;
  state.counters["s_per_mesh"] = r.meshed ? r.mesh_seconds / double(r.meshed) : 0.0;
  state.counters["glb_bytes"] = double(bytes);
  // The speed-up two threads could reach with these meshes' times: the work over the
  // makespan of the same greedy schedule the workers follow (each takes the next mesh).
  double work = 0, a = 0, b = 0;
  for (const MeshReport& m : r.reports) {
    work += m.seconds;
    (a <= b ? a : b) += m.seconds;
  }
  state.counters["two_thread_bound"] = std::max(a, b) > 0 ? work / std::max(a, b) : 0.0;
}
BENCHMARK(BM_Timeline)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// A spec of some 300 lines, as a writer's grows: the tide pool (the anemone, the star and
// their contact) with, between its items and its contact, copies of the urchin and of
// Urticina crassicornis (the species written from raw nodes), each copy's names its own.
std::vector<std::string> lsp_spec_lines() {
  const std::vector<std::string> tide = lines_of(example_text("tide_pool.yaml"));
  const auto contact = std::find_if(tide.begin(), tide.end(), [](const std::string& l) { return l.rfind("# The star", 0) == 0; });
  std::vector<std::string> out(tide.begin(), contact);
  const std::regex name("name: ([A-Za-z0-9_]+)");
  for (int k = 1; out.size() + std::size_t(tide.end() - contact) < 300; ++k) {
    const std::vector<std::string> species = lines_of(example_text(k % 2 ? "sea_urchin.yaml" : "urticina_crassicornis.yaml"));
    const auto scene = std::find(species.begin(), species.end(), "scene:");
    for (auto it = scene + 1; it != species.end(); ++it) out.push_back(std::regex_replace(*it, name, "name: $1_" + std::to_string(k)));
  }
  out.insert(out.end(), contact, tide.end());
  return out;
}

// reefc lsp's latency from a keystroke to its diagnostics: a didChange that rewrites one
// digit of that spec (the star's tip_lift, 40 and 41 in turn), sent on a pipe to the server
// (lsp::serve on a thread, as `reefc lsp` runs it), until its publishDiagnostics is read.
void BM_LspKeystroke(benchmark::State& state) {
  using nlohmann::json;
  const std::vector<std::string> lines = lsp_spec_lines();
  std::string text;
  int line = -1, character = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    text += lines[i] + "\n";
    if (const auto at = lines[i].find("tip_lift: 40"); at != std::string::npos) {
      line = int(i);
      character = int(at + 11);
    }
  }
  int to[2], from[2];
  if (line < 0 || ::pipe(to) != 0 || ::pipe(from) != 0) {
    state.SkipWithError("no spec or no pipe");
    return;
  }
  std::thread server([&] {
    compiler::lsp::serve(to[0], from[1]);
    ::close(from[1]);
  });
  compiler::lsp::MessageReader reader(from[0]);
  const auto send = [&](const std::string& method, const json& params, bool request = false) {
    json m = {{"jsonrpc", "2.0"}, {"method", method}, {"params", params}};
    if (request) m["id"] = method;
    compiler::lsp::write_message(to[1], m.dump());
  };
  const auto diagnostics = [&] {
    for (auto f = reader.next(); f.body; f = reader.next())
      if (json m = json::parse(*f.body); m.value("method", "") == "textDocument/publishDiagnostics") return m["params"];
    return json();
  };
  const std::string uri = "file:///bench/spec.yaml";
  send("initialize", {{"capabilities", json::object()}}, true);
  send("textDocument/didOpen", {{"textDocument", {{"uri", uri}, {"languageId", "yaml"}, {"version", 1}, {"text", text}}}});
  json published = diagnostics();
  int version = 1;
  // The process's CPU time (the server's thread all but alone uses it): on a loaded machine
  // the wall time waits for a core, the CPU time does not.
  const auto cpu_seconds = [] {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  };
  const double cpu_before = cpu_seconds();
  for (auto _ : state) {
    ++version;
    const json range = {{"start", {{"line", line}, {"character", character}}}, {"end", {{"line", line}, {"character", character + 1}}}};
    send("textDocument/didChange", {{"textDocument", {{"uri", uri}, {"version", version}}},
                                    {"contentChanges", {{{"range", range}, {"text", version % 2 ? "0" : "1"}}}}});
    published = diagnostics();
    if (published.is_null() || published["version"] != version) state.SkipWithError("diagnostics of another version");
  }
  const double cpu = cpu_seconds() - cpu_before;
  send("shutdown", nullptr, true);
  send("exit", nullptr);
  server.join();
  for (int fd : {to[0], to[1], from[0]}) ::close(fd);
  state.SetLabel(std::to_string(lines.size()) + " lines");
  state.counters["lines"] = double(lines.size());
  state.counters["cpu_ms"] = state.iterations() ? 1000 * cpu / double(state.iterations()) : 0.0;
  state.counters["diagnostics"] = published.is_null() ? -1.0 : double(published["diagnostics"].size());
}
BENCHMARK(BM_LspKeystroke)->Unit(benchmark::kMillisecond)->UseRealTime();

// A scene of many items, 12 anemones (Stomphia coccinea, two tentacle cycles), each its
// own height so that none shares a mesh, at draft and preview on 1 and 2 threads: scene
// items meshed per minute, and the file written. A bed of creatures (issue 29) is such a
// scene with more items.
std::string many_items_text(int count) {
  std::string s = "version: 1\nunits: cm\nseed: 5\nscene:\n";
  for (int i = 0; i < count; ++i)
    s += "  - kind: stomphia_coccinea\n    name: a_" + std::to_string(i) + "\n    transform: {translate: [" +
         std::to_string(8 * (i % 4)) + ", 0, " + std::to_string(8 * (i / 4)) + "], rotate: [0, " + std::to_string(37 * i % 360) +
         ", 0]}\n    tentacles: {cycles: [6, 10]}\n    body: {height: " + std::to_string(2.6 + 0.05 * i) + "}\n";
  return s;
}

void BM_ManyItems(benchmark::State& state) {
  const std::string text = many_items_text(12);
  const auto preset = static_cast<QualityPreset>(state.range(0));
  const auto threads = static_cast<unsigned>(state.range(1));
  std::size_t items = 0, bytes = 0;
  double seconds = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const LoadedSpec loaded = load_spec_text(text, "many_items.yaml");
    CompileOptions opt;
    opt.quality = preset;
    opt.threads = threads;
    const auto meshes = mesh_spec(*loaded.spec, opt);
    std::vector<NamedMesh> named;
    for (const auto& m : meshes) named.push_back({m.name, m.result.mesh});
    bytes = encode_gltf(named, gltf_options_for(*loaded.spec, loaded.hash, preset), true).main.size();
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    items = meshes.size();
  }
  state.SetLabel(std::string(preset_name(preset)) + ", " + std::to_string(threads) + " thread(s)");
  state.counters["items"] = double(items);
  state.counters["items_per_minute"] = seconds > 0 ? 60.0 * double(items) / seconds : 0.0;
  state.counters["glb_bytes"] = double(bytes);
}
BENCHMARK(BM_ManyItems)->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// examples/reef_bed.yaml with a tenth of its creatures (1 star, 9 urchins, 20 anemones) on
// its rock; empty if the example no longer has the counts this cuts.
std::string small_bed_text() {
  std::string text = example_text("reef_bed.yaml");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"count: 10\n", "count: 1\n"}, {"count: 90\n", "count: 9\n"},
                                 {"count: 200\n", "count: 20\n"}}) {
    const auto at = text.find(from);
    if (at == std::string::npos) return {};
    text.replace(at, from.size(), to);
  }
  return text;
}

// The small bed through reefc compile's own path (load, mesh, each mesh streamed into the
// .glb): creatures per minute at draft and preview on 1 and 2 threads, the rock's meshing
// and the load counted in the time.
void BM_Bed(benchmark::State& state) {
  const std::string text = small_bed_text();
  if (text.empty()) {
    state.SkipWithError("examples/reef_bed.yaml no longer has the counts 10, 90 and 200");
    return;
  }
  MeshStep step;
  step.quality = static_cast<QualityPreset>(state.range(0));
  step.threads = static_cast<unsigned>(state.range(1));
  step.stream_to = "/tmp/reef_bench_bed_" + std::to_string(::getpid()) + ".glb";
  std::size_t creatures = 0;
  double seconds = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const LoadedSpec loaded = load_spec_text(text, "reef_bed_30.yaml");
    if (!loaded.spec) {
      state.SkipWithError("the small bed does not load");
      return;
    }
    Built built = mesh_loaded(loaded, "reef_bed_30.yaml", step);
    if (!built.status.ok() || !built.stream->finish().ok()) {
      state.SkipWithError(("the small bed did not compile: " + built.status.message).c_str());
      return;
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    creatures = static_cast<std::size_t>(std::count_if(loaded.spec->items.begin(), loaded.spec->items.end(),
                                                       [](const SceneItem& i) { return !i.bed.empty(); }));
  }
  std::error_code ec;
  state.counters["glb_bytes"] = double(std::filesystem::file_size(step.stream_to, ec));
  std::filesystem::remove(step.stream_to, ec);
  state.SetLabel(std::string(preset_name(*step.quality)) + ", " + std::to_string(step.threads) + " thread(s)");
  state.counters["creatures"] = double(creatures);
  state.counters["creatures_per_minute"] = seconds > 0 ? 60.0 * double(creatures) / seconds : 0.0;
}
BENCHMARK(BM_Bed)->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

// The heap as reefc prepares it, so that the figures are the command's.
int main(int argc, char** argv) {
  reef::prepare_heap_for_meshing();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
