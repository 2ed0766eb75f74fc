#pragma once
// A timeline's frames meshed: each frame's tree lowered like any spec, each scene item's
// mesh made once per distinct subtree (equal canonical dumps share one mesh), items that
// only move rigidly meshed once and moved by their node, meshes made in parallel with the
// same bytes at any thread count.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reef/compiler/compile.hpp"
#include "reef/export/gltf_anim.hpp"

namespace reef::compiler {

struct TimelineOptions {
  std::optional<QualityPreset> quality;  // overrides the spec's preset
  unsigned threads = 0;                  // meshes made at once; 0: hardware
  double time_limit_seconds = 0;         // per mesh; 0: none
  const std::atomic<bool>* cancel = nullptr;  // MeshOptions::cancel, for every mesh
  // After every mesh: meshes done of all, frames whose every mesh is done.
  std::function<void(std::size_t meshes_done, std::size_t meshes, std::size_t frames_done, std::size_t frames)> progress;
};

struct TimelineResult {
  Status status;                 // the first failure, if any
  Flipbook book;                 // times, items with their distinct meshes, one clip per phase and the whole
  std::size_t frames = 0;        // frames of the timeline
  std::size_t item_frames = 0;   // frames x scene items: the meshes a naive flipbook would make
  std::size_t meshed = 0;        // distinct meshes actually made
  std::vector<MeshReport> reports;  // one per distinct mesh
  double lower_seconds = 0, mesh_seconds = 0;  // the frames' lowering (at load, when it lowered them) and the meshes
  double reused_share() const { return item_frames ? 1.0 - double(meshed) / double(item_frames) : 0.0; }
};

// The glTF animations: one per phase, then the whole timeline.
std::vector<AnimationClip> timeline_clips(const Timeline& timeline);

// `loaded` must hold a timeline (loaded.timeline and loaded.document set).
TimelineResult mesh_timeline(const LoadedSpec& loaded, const TimelineOptions& options);

// The meshes of frame f, each moved by its item's rigid motion (model units).
std::vector<Mesh> frame_meshes(const Flipbook& book, std::size_t frame);

// The canonical tree dump of the frame at time t (all tracks applied); "" with
// diagnostics when it does not lower.
std::string dump_frame(const LoadedSpec& loaded, double t, Diagnostics& diagnostics);

}  // namespace reef::compiler
