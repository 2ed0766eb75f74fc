#pragma once
// The one table of output writers, keyed by the file name's extension: what each can carry
// and how it encodes a meshed scene. Every command picks its writer here before any meshing,
// so a combination no writer carries is refused before any work.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "reef/export/gltf.hpp"
#include "reef/export/gltf_anim.hpp"

namespace reef::compiler {

// A meshed scene as the writers take it: static items, or a timeline's flipbook.
struct Scene {
  const std::vector<NamedMesh>& items;
  const Flipbook* book = nullptr;  // set for an animated scene
  const GltfOptions& gltf;
  std::string title;  // a page's caption: the spec's name
};

// A file's bytes and where they go. A writer's main file comes last, its companions (a
// .gltf's .bin) first, so that a main file that exists always finds them.
struct FileBytes {
  std::string path;
  std::vector<unsigned char> bytes;
};

struct Writer {
  std::string_view extension;  // lower case, with its dot
  std::string_view what;       // for the list of what is supported
  bool animation = false;      // a timeline's frames and clips
  bool several_items = false;  // scene items side by side
  bool materials = false;      // per-part materials
  bool single_file = false;    // one file, so it may go to stdout
  std::vector<FileBytes> (*encode)(const Scene& scene, const std::string& path) = nullptr;
  // A static scene to a file can go out as its meshes are done (GltfStream), its bytes
  // those of encode.
  bool streams = false;
};

std::span<const Writer> writers();
// By the path's extension, matched without regard to case (x.GLB is a .glb, as file
// managers and other tools read it); nullptr when no writer has it.
const Writer* writer_for_path(const std::string& path);
// By the extension without its dot ("glb"), for --format.
const Writer* writer_named(std::string_view name);
// What the table holds (those that `keep`, when given), one writer a line, for refusals.
std::string supported_writers(bool (*keep)(const Writer&) = nullptr);

}  // namespace reef::compiler
