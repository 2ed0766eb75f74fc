#include "reef/compiler/compile.hpp"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <thread>

#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/check/warnings.hpp"
#include "reef/compiler/source/input.hpp"
#include "reef/compiler/lower/creatures.hpp"

namespace reef::compiler {

namespace {
std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}
// Every frame of a timeline must lower like any spec.
void check_timeline(const Value& doc, LoadedSpec& out, Diagnostics& local, unsigned threads) {
  out.timeline = read_timeline(doc, local);
  if (!out.timeline) return;
  const auto start = std::chrono::steady_clock::now();
  if (auto frames = lower_frames(doc, *out.timeline, threads, local))
    out.frames = std::make_shared<const std::vector<CompiledSpec>>(std::move(*frames));
  out.frames_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.document = std::make_shared<const Value>(doc);
}
}  // namespace

LoadedSpec load_spec_text(const std::string& text, const std::string& name, const ReaderLimits& limits, unsigned threads) {
  LoadedSpec out;
  out.hash = fnv1a(text);
  out.source = text;
  std::optional<Value> doc = read_document(text, name, out.diagnostics, limits);
  if (!doc || out.diagnostics.has_errors()) return out;
  Diagnostics local;
  if (validate_against_schema(*doc, local)) {
    out.spec = lower_spec(*doc, local);
    if (out.spec) warn_about(*doc, *out.spec, local);
    if (out.spec && doc->find("timeline")) check_timeline(*doc, out, local, threads);
  }
  local.set_file(name);
  for (const Diagnostic& d : local.list()) out.diagnostics.add(d);
  if (out.diagnostics.has_errors()) out.spec.reset();
  return out;
}

LoadedSpec load_spec(const std::string& path, const ReaderLimits& limits, unsigned threads) {
  return load_spec_read(read_source(path, limits.max_bytes), path, limits, threads);
}

LoadedSpec load_spec_read(const SourceRead& read, const std::string& path, const ReaderLimits& limits, unsigned threads) {
  if (read.text) return load_spec_text(*read.text, source_name(path), limits, threads);
  LoadedSpec out;
  if (read.too_large) {
    const std::string size = read.size > limits.max_bytes + 1 ? std::to_string(read.size) : "more than " + std::to_string(limits.max_bytes);
    out.diagnostics.error(DiagnosticCode::file_too_large, {}, "",
                          "the file has " + size + " bytes, over the limit of " + std::to_string(limits.max_bytes),
                          "a spec is a few kilobytes; split a large scene, or check that this is the file meant");
  } else {
    out.io_failed = true;
    out.diagnostics.error(DiagnosticCode::io_error, {}, "", "cannot read the file: " + read.error);
  }
  out.diagnostics.set_file(source_name(path));
  return out;
}

Status check_item_pieces(const SceneItem& item, std::size_t found) {
  Status s = check_pieces(found, item.pieces);
  if (s.ok()) return s;
  if (item.creature) s.message += " (a " + item.kind + " is always one piece)";
  else
    s.message += " (" + item.pointer + "/pieces says " + std::to_string(item.pieces) + "; pieces: any accepts any number)";
  return s;
}

std::vector<ItemMesh> mesh_spec(const CompiledSpec& spec, const CompileOptions& options) {
  std::vector<ItemMesh> out(spec.items.size());
  MeshOptions base;
  base.quality = options.quality ? quality_for(*options.quality) : spec.quality;
  base.max_triangles = spec.max_triangles;
  base.time_limit_seconds = options.time_limit_seconds;
  base.must_fit = spec.bounds;
  base.parallel_mesher = options.parallel_mesher;
  base.cancel = options.cancel;
  unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  const bool concurrent_checks = threads > 1;  // the same answer either way
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < spec.items.size(); i = next++) {
      MeshOptions mo = base;
      mo.concurrent_checks = concurrent_checks;
      mo.pieces = spec.items[i].pieces;
      if (std::getenv("REEF_DEV_PIECES")) mo.pieces = 0;
      const std::string name = spec.items[i].name;
      if (options.progress)
        mo.progress = [&options, name](std::size_t e, std::size_t expected) { options.progress(name, e, expected); };
      out[i].name = name;
      out[i].result = mesh_tree(spec.tree, spec.items[i].root, mo);
      if (out[i].result.status.code == StatusCode::mesh_components)
        out[i].result.status = check_item_pieces(spec.items[i], out[i].result.report.final_check.components);
    }
  };
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, spec.items.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return out;
}

Coverage feature_coverage(const Mesh& mesh, const std::vector<Feature>& features, const std::string& item,
                          const std::string& kind, double slack) {
  Coverage c;
  for (const Feature& f : features) {
    if (f.item != item || f.kind != kind) continue;
    // An apex feature (a bump) shows when the mesh rises above its centre to nearly its
    // radius (the bare body lies at most half a radius above it). Deeper ones may rightly vanish.
    const ReportedFeature* declared = find_reported_feature(kind);
    const bool apex = declared && declared->check == FeatureCheck::apex;
    if (apex && f.depth >= 0.5 * f.radius) continue;
    ++c.total;
    for (const vec3& v : mesh.positions) {
      const vec3 d = v - f.position;
      bool hit = false;
      if (apex) {
        const double along = glm::dot(d, f.direction);
        hit = along >= 0.8 * f.radius && along <= 3.0 * f.radius && glm::length(d - along * f.direction) <= 0.6 * f.radius;
      } else {
        hit = glm::dot(d, d) <= slack * slack * f.radius * f.radius;
      }
      if (hit) {
        ++c.present;
        break;
      }
    }
  }
  return c;
}

GltfOptions gltf_options_for(const CompiledSpec& spec, const std::string& hash, QualityPreset preset, bool reproducible) {
  GltfOptions o;
  o.metres_per_unit = spec.tree.metres_per_unit;
  o.generator = std::string("Reef ") + kReefVersion;
  o.extras = {{"spec_hash", hash}, {"seed", std::to_string(spec.seed)}, {"quality", std::string(preset_name(preset))}};
  // Said only when it is so, so that reproducible files keep their bytes.
  if (!reproducible) o.extras["reproducible"] = "false";
  o.roughness = spec.roughness;
  o.transmission = spec.transmission;
  return o;
}

}  // namespace reef::compiler
