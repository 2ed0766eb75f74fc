#include "reef/compiler/timeline/cli.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "reef/compiler/api.hpp"
#include "reef/compiler/api/console.hpp"
#include "reef/compiler/api/report.hpp"
#include "reef/compiler/source/input.hpp"
#include "reef/compiler/timeline/frames.hpp"
#include "reef/io/atomic_file.hpp"
#include "reef/render/gif.hpp"

namespace reef::compiler {

namespace {

constexpr int kOk = 0, kInvalid = 1, kUsage = 2;

std::optional<int> load(const std::string& path, const std::string& colour, LoadedSpec& loaded, unsigned threads = 0) {
  loaded = load_spec(path, {}, threads);
  print_diagnostics(loaded, DiagnosticFormat::text, colour_mode_from(colour).value_or(ColourMode::automatic), std::cerr,
                    STDERR_FILENO);
  if (!loaded.spec) return loaded.io_failed ? kUsage : kInvalid;
  if (!loaded.timeline) {
    std::cerr << "reefc: error: " << printable(path) << " has no timeline\n";
    return kUsage;
  }
  return std::nullopt;
}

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

std::optional<int> mesh(const TimelineCliArgs& a, LoadedSpec& loaded, TimelineResult& result, QualityPreset& preset) {
  if (auto code = load(a.spec, a.colour, loaded, a.threads)) return code;
  TimelineOptions opt;
  if (!a.quality.empty()) {
    std::string error;
    opt.quality = parse_quality(a.quality, error);
    if (!opt.quality) {
      std::cerr << "reefc: " << error << "\n";
      return kUsage;
    }
  }
  preset = opt.quality.value_or(loaded.spec->preset);
  opt.threads = a.threads;
  opt.time_limit_seconds = a.time_limit;
  FrameProgress progress(a.quiet || a.json);
  opt.progress = [&](std::size_t md, std::size_t m, std::size_t fd, std::size_t f) { progress(md, m, fd, f); };
  result = mesh_timeline(loaded, opt);
  progress.finish();
  if (!result.status.ok()) {
    std::cerr << printable(a.spec) << ": error: " << printable(result.status.message) << "\n";
    return kInvalid;
  }
  if (!a.quiet && !a.json)
    std::fprintf(stderr, "reefc: %zu frames, %zu meshes made for %zu item-frames (%.0f %% reused), mesh %.2f s (%.2f frames/s)\n",
                 result.frames, result.meshed, result.item_frames, 100 * result.reused_share(), result.mesh_seconds,
                 result.mesh_seconds > 0 ? double(result.frames) / result.mesh_seconds : 0.0);
  return std::nullopt;
}

// The frame shown for a phase on the sheet: the one at its middle.
std::size_t phase_frame(const Timeline& tl, const Phase& p) { return tl.frame_at(p.start + 0.5 * p.duration); }

}  // namespace

bool has_timeline(const std::string& path) {
  const std::optional<std::string> text = read_source(path, ReaderLimits{}.max_bytes).text;
  if (!text) return false;
  Diagnostics d;
  std::optional<Value> doc = read_document(*text, path, d);
  return doc && doc->type == Value::Type::mapping && doc->find("timeline");
}

int timeline_compile(const TimelineCliArgs& a) {
  if (std::filesystem::path(a.out).extension() == ".gltf") {
    std::cerr << "reefc: error: a timeline compiles to a .glb only, found '" << printable(a.out) << "'\n";
    return kUsage;
  }
  LoadedSpec loaded;
  TimelineResult result;
  QualityPreset preset = QualityPreset::preview;
  if (auto code = mesh(a, loaded, result, preset)) return *code;
  GltfOptions go = gltf_options_for(*loaded.spec, loaded.hash, preset);
  go.extras["frames"] = std::to_string(result.frames);
  go.extras["fps"] = format_number(loaded.timeline->fps);
  go.quantise = true;  // a flipbook holds many meshes: quantised attributes keep the file small
  const std::vector<unsigned char> bytes = encode_animated_glb(result.book, go);
  if (Status s = write_file_atomically(a.out, bytes); !s.ok()) {
    std::cerr << "reefc: error: " << printable(s.message) << "\n";
    return kUsage;
  }
  if (a.json) {
    nlohmann::ordered_json j;
    add_output(j, a.out, preset);
    j["frames"] = result.frames;
    j["item_frames"] = result.item_frames;
    j["meshes"] = result.meshed;
    j["reused_share"] = result.reused_share();
    j["lower_seconds"] = result.lower_seconds;
    j["mesh_seconds"] = result.mesh_seconds;
    j["bytes"] = bytes.size();
    for (const AnimationClip& c : result.book.clips)
      j["animations"].push_back({{"name", c.name}, {"first_frame", c.first}, {"last_frame", c.last}});
    std::cout << j.dump(2) << "\n";
  }
  return kOk;
}

int timeline_render(const TimelineCliArgs& a, RenderSettings rs, const std::string& gif_path) {
  LoadedSpec loaded;
  TimelineResult result;
  QualityPreset preset = QualityPreset::preview;
  if (auto code = mesh(a, loaded, result, preset)) return *code;
  const Timeline& tl = *loaded.timeline;
  // One framing for every frame, so that the motion shows: around the items that change
  // shape (all of them when none does), with room for what comes near them.
  Box fit, all;
  for (std::size_t f = 0; f < result.frames; ++f) {
    const std::vector<Mesh> meshes = frame_meshes(result.book, f);
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      const Box b = meshes[i].bounds();
      all.expand(b);
      if (result.book.items[i].meshes.size() > 1) fit.expand(b);
    }
  }
  if (fit.empty()) fit = all;
  else {
    const vec3 c = fit.centre(), h = 0.5 * (fit.hi - fit.lo) * 1.4;
    fit = Box{c - h, c + h};
  }
  rs.fit = fit;
  rs.sheet = false;
  // The sheet: one frame per phase, in rows of three.
  const int cols = static_cast<int>(std::min<std::size_t>(3, tl.phases.size()));
  const int rows = static_cast<int>((tl.phases.size() + std::size_t(cols) - 1) / std::size_t(cols));
  RenderSettings tile = rs;
  tile.width = std::max(16, rs.width / cols);
  tile.height = std::max(16, rs.height / rows);
  Image sheet{tile.width * cols, tile.height * rows, {}};
  sheet.rgb.assign(std::size_t(sheet.width) * std::size_t(sheet.height) * 3, 0);
  for (std::size_t p = 0; p < tl.phases.size(); ++p) {
    const std::vector<Mesh> meshes = frame_meshes(result.book, phase_frame(tl, tl.phases[p]));
    const Image img = render(meshes, tile);
    const int ox = int(p % std::size_t(cols)) * tile.width, oy = int(p / std::size_t(cols)) * tile.height;
    for (int y = 0; y < tile.height; ++y)
      std::copy_n(img.rgb.begin() + std::ptrdiff_t(3 * std::size_t(y) * std::size_t(tile.width)), 3 * tile.width,
                  sheet.rgb.begin() + std::ptrdiff_t(3 * (std::size_t(oy + y) * std::size_t(sheet.width) + std::size_t(ox))));
  }
  if (Status s = write_png(sheet, a.out); !s.ok()) {
    std::cerr << "reefc: error: " << printable(s.message) << "\n";
    return kUsage;
  }
  // The animated preview: every frame at a quarter of the sheet's area per frame.
  RenderSettings anim = rs;
  anim.width = std::max(16, rs.width / 2);
  anim.height = std::max(16, rs.height / 2);
  std::vector<Image> frames;
  for (std::size_t f = 0; f < result.frames; ++f) frames.push_back(render(frame_meshes(result.book, f), anim));
  const std::string gif = gif_path.empty() ? std::filesystem::path(a.out).replace_extension(".gif").string() : gif_path;
  if (Status s = write_gif(frames, 1.0 / tl.fps, gif); !s.ok()) {
    std::cerr << "reefc: error: " << printable(s.message) << "\n";
    return kUsage;
  }
  if (!a.quiet) std::fprintf(stderr, "reefc: wrote %s (one frame per phase) and %s (%zu frames)\n", a.out.c_str(), gif.c_str(), frames.size());
  return kOk;
}

int timeline_tree(const std::string& spec, std::optional<long> frame, std::optional<double> time, const std::string& out,
                  const std::string& colour) {
  LoadedSpec loaded;
  if (auto code = load(spec, colour, loaded)) return *code;
  const Timeline& tl = *loaded.timeline;
  double t = time.value_or(0.0);
  if (frame) {
    if (*frame < 0 || std::size_t(*frame) >= tl.frame_count()) {
      std::cerr << "reefc tree: --frame must be from 0 to " << tl.frame_count() - 1 << ", found " << *frame << "\n";
      return kUsage;
    }
    t = tl.frame_time(std::size_t(*frame));
  } else if (t < 0 || t > tl.duration()) {
    std::cerr << "reefc tree: --time must be from 0 to " << format_number(tl.duration()) << " s, found " << format_number(t) << "\n";
    return kUsage;
  }
  LoadedSpec frame_diagnostics;  // the frame's own, shown under the spec's lines
  frame_diagnostics.source = loaded.source;
  const std::string dump = dump_frame(loaded, t, frame_diagnostics.diagnostics);
  frame_diagnostics.diagnostics.set_file(source_name(spec));
  print_diagnostics(frame_diagnostics, DiagnosticFormat::text, colour_mode_from(colour).value_or(ColourMode::automatic),
                    std::cerr, STDERR_FILENO);
  if (dump.empty()) return kInvalid;
  if (out.empty() || out == "-") {
    std::cout << dump;
    return kOk;
  }
  if (Status s = write_file_atomically(out, std::span(reinterpret_cast<const unsigned char*>(dump.data()), dump.size())); !s.ok()) {
    std::cerr << "reefc: error: " << printable(s.message) << "\n";
    return kUsage;
  }
  return kOk;
}

}  // namespace reef::compiler
