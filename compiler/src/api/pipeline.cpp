#include "reef/compiler/api/pipeline.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "reef/compiler/api/console.hpp"
#include "reef/compiler/api/report.hpp"
#include "reef/compiler/mesh_in_order.hpp"
#include "reef/compiler/source/diagnostic.hpp"
#include "reef/compiler/source/reader.hpp"
#include "reef/format.hpp"
#include "reef/io/atomic_file.hpp"

namespace reef::compiler {

namespace fs = std::filesystem;

namespace {

// Frames done and time left: a live line on a terminal, a line per tenth otherwise.
struct FrameProgress {
  bool quiet, live;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::size_t last_tenth = 0;
  explicit FrameProgress(bool q) : quiet(q), live(live_progress(q)) {}
  void operator()(std::size_t meshes_done, std::size_t meshes, std::size_t frames_done, std::size_t frames) {
    if (quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double left = meshes_done ? elapsed * double(meshes - meshes_done) / double(meshes_done) : 0.0;
    const std::size_t tenth = meshes ? 10 * meshes_done / meshes : 10;
    if (!live && tenth == last_tenth && meshes_done != meshes) return;
    last_tenth = tenth;
    std::fprintf(stderr, "%sreefc: frames %zu/%zu done (mesh %zu/%zu), ~%.1f s left%s", live ? "\r\033[K" : "", frames_done,
                 frames, meshes_done, meshes, left, live ? "" : "\n");
    std::fflush(stderr);
  }
  void finish() const {
    if (live) std::fprintf(stderr, "\r\033[K");
  }
};

// Meshes go out in the spec's order as they are done: to the stream (each then freed), or
// into b.items for the writer table. Each item's report is made while its mesh is at hand
// (an alike item's from the mesh it shares, when that goes out).
void mesh_static(const LoadedSpec& loaded, const MeshStep& step, Built& b) {
  CompileOptions opt;
  opt.quality = step.quality;
  opt.time_limit_seconds = step.time_limit;
  opt.threads = step.threads;
  opt.parallel_mesher = step.parallel_mesher;
  opt.cancel = step.cancel;
  const Progress progress(step.quiet);
  const Clock clock;
  if (!step.quiet)
    opt.progress = [&](const std::string& item, std::size_t e, std::size_t expected) {
      progress.meshing(item, e, expected, clock.seconds());
    };
  if (step.shard) opt.only = shard_items(*loaded.spec, step.shard->index, step.shard->count);
  b.gltf = gltf_options_for(*loaded.spec, loaded.hash, b.preset, !step.parallel_mesher);
  if (step.shard) {
    b.gltf.extras["shard"] = std::to_string(step.shard->index) + "/" + std::to_string(step.shard->count);
    b.gltf.extras["shard_items"] = std::to_string(loaded.spec->items.size());
  }
  if (!step.stream_to.empty()) {
    b.stream = std::make_unique<GltfStream>(step.stream_to, b.gltf);
    if (!b.stream->status().ok()) return;  // a file that cannot be written is known before any meshing
  }
  std::vector<std::vector<std::size_t>> sharing;  // each result's alike results after it
  std::size_t nodes = 0;
  InOrder in_order;
  in_order.ahead_per_thread = b.stream ? kMeshesAheadPerThread : 0;
  in_order.done = [&](std::vector<ItemMesh>& results, std::size_t k) {
    if (k == 0) {
      b.node_of.assign(results.size(), 0);
      b.reports.resize(results.size());
      sharing.resize(results.size());
      for (std::size_t i = 0; i < results.size(); ++i)
        if (results[i].mesh_of) sharing[*results[i].mesh_of].push_back(i);
    }
    ItemMesh& m = results[k];
    if (!m.result.status.ok()) {
      if (b.status.ok()) b.status = Status::error(m.result.status.code, "scene item '" + m.name + "': " + m.result.status.message);
      return;
    }
    if (!m.mesh_of) {
      b.reports[k] = item_report(m, m.placement ? moved_mesh(m.result.mesh, *m.placement) : m.result.mesh, *loaded.spec);
      for (std::size_t i : sharing[k]) {
        ItemMesh alike = results[i];
        alike.result.report = m.result.report;
        b.reports[i] = item_report(alike, moved_mesh(m.result.mesh, *alike.placement), *loaded.spec);
        (*b.reports[i])["mesh_of"] = m.name;  // shares that item's mesh
      }
    }
    NamedMesh nm{m.name, m.mesh_of ? Mesh{} : std::move(m.result.mesh)};
    if (m.mesh_of) nm.mesh_of = b.node_of[*m.mesh_of];
    nm.placement = m.placement;
    if (step.shard) nm.extras["item"] = std::to_string(m.item);
    b.node_of[k] = nodes++;
    if (b.stream) b.stream->add(nm);
    else b.items.push_back(std::move(nm));
  };
  MeshingStats stats;
  b.results = mesh_spec_in_order(*loaded.spec, opt, in_order, &stats);
  b.most_meshes_held = stats.most_held;
}

void mesh_frames(const LoadedSpec& loaded, const MeshStep& step, Built& b) {
  TimelineOptions opt;
  opt.quality = step.quality;
  opt.threads = step.threads;
  opt.time_limit_seconds = step.time_limit;
  opt.cancel = step.cancel;
  FrameProgress progress(step.quiet);
  opt.progress = [&](std::size_t md, std::size_t m, std::size_t fd, std::size_t f) { progress(md, m, fd, f); };
  b.timeline = mesh_timeline(loaded, opt);
  progress.finish();
  const TimelineResult& r = *b.timeline;
  b.status = r.status;
  if (r.status.ok() && !step.quiet)
    std::fprintf(stderr, "reefc: %zu frames, %zu meshes made for %zu item-frames (%.0f %% reused), mesh %.2f s (%.2f frames/s)\n",
                 r.frames, r.meshed, r.item_frames, 100 * r.reused_share(), r.mesh_seconds,
                 r.mesh_seconds > 0 ? double(r.frames) / r.mesh_seconds : 0.0);
  b.gltf = gltf_options_for(*loaded.spec, loaded.hash, b.preset);
  b.gltf.extras["frames"] = std::to_string(r.frames);
  b.gltf.extras["fps"] = format_number(loaded.timeline->fps);
  b.gltf.quantise = true;  // a flipbook holds many meshes: quantised attributes keep the file small
}

}  // namespace

ExitCode refuse(const std::string& message) {
  // A message may quote what the user typed: printable, but its own line breaks kept.
  std::string shown;
  for (std::size_t from = 0; from <= message.size();) {
    const std::size_t nl = std::min(message.find('\n', from), message.size());
    shown += printable(std::string_view(message).substr(from, nl - from));
    if (nl < message.size()) shown += '\n';
    from = nl + 1;
  }
  std::cerr << "reefc: error: " << shown << "\n";
  return ExitCode::usage;
}

const Writer* choose_writer(const std::string& output, const std::string& format, std::string& error) {
  const bool to_stdout = output == "-";
  const Writer* named = format.empty() ? nullptr : writer_named(format);
  if (!format.empty() && !named) {
    error = "--format '" + format + "' names no writer; supported:" + supported_writers();
    return nullptr;
  }
  const Writer* w = to_stdout ? (named ? named : writer_named("glb")) : writer_for_path(output);
  if (!w) {
    const std::string ext = fs::path(output).extension().string();
    error = "cannot write '" + output + "': " + (ext.empty() ? "it has no extension" : "no writer for '" + ext + "'") +
            " (a file is what its name says); supported:" + supported_writers();
  } else if (named && named != w) {
    error = "--format " + format + " but '" + output + "' names a " + std::string(w->extension) + " file";
    w = nullptr;
  } else if (to_stdout && !w->single_file) {
    error = "a " + std::string(w->extension) + " is more than one file and cannot go to stdout; supported there:" +
            supported_writers([](const Writer& x) { return x.single_file; });
    w = nullptr;
  }
  return w;
}

std::string unwritable(const std::string& path) {
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (fs::is_directory(p, ec)) return "cannot write '" + path + "': it is a folder";
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return "cannot write into folder '" + dir.string() + "': " + std::strerror(errno);
  return {};
}

namespace {
std::string no_animation(const Writer& w) {
  return "a " + std::string(w.extension) + " cannot carry a timeline's animation; a timeline writes:" +
         supported_writers([](const Writer& x) { return x.animation; });
}
}  // namespace

std::string cannot_carry_text(const Writer& w, const std::string& text, const std::string& name) {
  if (w.animation) return {};
  Diagnostics d;
  const std::optional<Value> doc = read_document(text, name, d);
  return doc && doc->type == Value::Type::mapping && doc->find("timeline") ? no_animation(w) : std::string();
}

bool has_timeline_text(const std::string& text, const std::string& name) {
  Diagnostics d;
  const std::optional<Value> doc = read_document(text, name, d);
  return doc && doc->type == Value::Type::mapping && doc->find("timeline");
}

std::string cannot_carry(const Writer& w, const LoadedSpec& loaded, bool parallel_mesher) {
  if (!loaded.timeline) return {};
  if (!w.animation) return no_animation(w);
  if (parallel_mesher) return "--unreproducible-parallel-mesh does not go with a timeline";
  return {};
}

MeshStep mesh_step(const CompileRequest& r, std::optional<QualityPreset> quality) {
  MeshStep s;
  s.quality = quality;
  s.time_limit = r.time_limit;
  s.threads = r.threads;
  s.parallel_mesher = r.parallel_mesher;
  s.quiet = r.quiet || r.json;
  s.on_mesh = r.on_mesh;
  std::string error;
  if (!r.seeds && !r.shard.empty()) s.shard = parse_shard(r.shard, error);  // --seeds shards its seeds instead
  return s;
}

Built mesh_loaded(const LoadedSpec& loaded, const std::string& spec_path, const MeshStep& step) {
  Built b;
  b.preset = step.quality.value_or(loaded.spec->preset);
  b.title = fs::path(spec_path).stem().string();
  if (step.on_mesh) step.on_mesh(spec_path);
  if (loaded.timeline) mesh_frames(loaded, step, b);
  else mesh_static(loaded, step, b);
  return b;
}

LoadedSpec item_failures(const std::string& spec_path, const LoadedSpec& loaded, const Built& built) {
  LoadedSpec failures;
  failures.source = loaded.source;
  for (std::size_t i = 0; i < built.results.size(); ++i) {
    const ItemMesh& m = built.results[i];
    if (m.result.status.ok()) continue;
    const StatusCode s = m.result.status.code;
    const bool limit = s == StatusCode::triangle_budget || s == StatusCode::time_limit || s == StatusCode::mesh_components;
    const SceneItem& item = loaded.spec->items[m.item];
    failures.diagnostics.error(limit ? DiagnosticCode::limit : DiagnosticCode::semantic, item.position, item.pointer,
                               "scene item '" + m.name + "': " + m.result.status.message);
  }
  failures.diagnostics.set_file(spec_path);
  return failures;
}

Status write_files(const std::vector<FileBytes>& files, bool to_stdout) {
  if (to_stdout) {
    const std::vector<unsigned char>& bytes = files.back().bytes;
    std::cout.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    std::cout.flush();
    if (!std::cout) return Status::error(StatusCode::io_error, std::string("cannot write to stdout: ") + std::strerror(errno));
    return Status::success();
  }
  for (const FileBytes& f : files)
    if (Status s = write_file_atomically(f.path, f.bytes); !s.ok()) return s;
  return Status::success();
}

}  // namespace reef::compiler
