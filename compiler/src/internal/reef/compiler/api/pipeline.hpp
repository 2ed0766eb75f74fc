#pragma once
// The one pipeline under every command that meshes: checks (before any work) -> load ->
// lower (static, or a timeline's frames) -> mesh -> encode with the writer table -> write
// (a static scene's .glb or .gltf file streamed as its meshes come instead, the same bytes).
// `compile`, `compile --seeds` and `render` are thin shapes of it.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "reef/compiler/api.hpp"
#include "reef/compiler/api/writers.hpp"
#include "reef/compiler/compile.hpp"
#include "reef/compiler/population.hpp"
#include "reef/compiler/timeline/frames.hpp"
#include "reef/export/gltf_stream.hpp"

namespace reef::compiler {

// Prints "reefc: error: MESSAGE" and gives the usage exit code.
ExitCode refuse(const std::string& message);

// The writer for a file name (or, for "-", the --format one), refused with the list of what
// is supported when there is none or it cannot take this destination.
const Writer* choose_writer(const std::string& output, const std::string& format, std::string& error);
// Why nothing could be written at `path` (its folder missing or read-only, or a folder in
// its place), with the system's reason; empty when it can be.
std::string unwritable(const std::string& path);
// Why this writer cannot take this spec (a timeline to a writer without animation); empty when it can.
std::string cannot_carry(const Writer& writer, const LoadedSpec& loaded, bool parallel_mesher);
// The same from the spec's text alone, read but not checked: at once, before a timeline's
// frames are lowered.
std::string cannot_carry_text(const Writer& writer, const std::string& text, const std::string& name);

// How every shape meshes.
struct MeshStep {
  std::optional<QualityPreset> quality;  // overrides the spec's preset
  double time_limit = 0;
  unsigned threads = 0;
  bool parallel_mesher = false;
  bool quiet = true;  // no progress on stderr
  const std::atomic<bool>* cancel = nullptr;  // set: meshing stops with StatusCode::cancelled
  std::function<void(const std::string& spec)> on_mesh;
  // compile --shard K/N: only shard K's items (shard_items), each node naming its item, the
  // file naming the shard, for merge.
  std::optional<Shard> shard = std::nullopt;
  // A static scene's .glb or .gltf streamed here as its meshes are done (each freed once
  // written), to be put in place by Built::stream->finish(); empty: every mesh held in
  // Built::items for the writer table.
  std::string stream_to = {};
};
MeshStep mesh_step(const CompileRequest& request, std::optional<QualityPreset> quality);

// One spec meshed, ready for its writer.
struct Built {
  QualityPreset preset = QualityPreset::preview;
  std::vector<ItemMesh> results;          // a static spec: every item's, failed ones too (meshes moved to items)
  std::vector<NamedMesh> items;           // a static spec: the meshed items
  std::vector<std::size_t> node_of;       // each meshed result's node in items
  std::optional<TimelineResult> timeline;  // a timeline: its flipbook
  std::vector<std::optional<nlohmann::ordered_json>> reports;  // each meshed result's item_report
  std::unique_ptr<GltfStream> stream;     // MeshStep::stream_to's file, when set, not yet in place
  std::size_t most_meshes_held = 0;       // made and not yet written or freed, at once
  GltfOptions gltf;
  std::string title;  // the spec file's stem
  Status status;      // the first failure, "scene item 'x': ..." for items
  Scene scene() const { return {items, timeline ? &timeline->book : nullptr, gltf, title}; }
};
Built mesh_loaded(const LoadedSpec& loaded, const std::string& spec_path, const MeshStep& step);

// The static items that did not mesh, as diagnostics at the items in the spec (with its
// source, for the excerpts); none when every item meshed or the spec is a timeline.
LoadedSpec item_failures(const std::string& spec_path, const LoadedSpec& loaded, const Built& built);

// The files at their paths, companions first, each atomically; or the one file to stdout.
Status write_files(const std::vector<FileBytes>& files, bool to_stdout);

// Whether the spec's text, read but not checked, has a timeline.
bool has_timeline_text(const std::string& text, const std::string& name);

// `reefc compile --seeds`: the request's output is a template.
ExitCode run_population(const CompileRequest& request);

}  // namespace reef::compiler
