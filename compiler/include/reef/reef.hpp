#pragma once
// Reef's front door: a spec (text or file) compiled into a scene, with its diagnostics as
// values; the scene meshed with options; the meshes written by file name (the extension
// picks the writer: .glb, .gltf with its .bin, .html) or to a stream. Everything else,
// the node kinds, descriptors, creature registry and heap tuning, stays private.
#include <cstddef>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "reef/status.hpp"

namespace reef {

// "0.1.0".
std::string_view version();

// One diagnostic: where, what, and the line reefc prints for it.
struct Message {
  std::string file;
  int line = 0, column = 0;  // 1-based; 0 when the message has no position
  std::string pointer;       // JSON pointer to the value
  bool error = true;         // else a warning
  std::string text;          // "file:line:col: error: /pointer: ... [code]"
};

// A checked, lowered spec: static, or a timeline of frames.
class Scene {
 public:
  struct Impl;
  explicit Scene(std::unique_ptr<Impl> impl);
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  ~Scene();
  bool animated() const;
  std::vector<std::string> items() const;  // the scene items' names
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct Compiled {
  std::optional<Scene> scene;     // set when the spec is valid
  std::vector<Message> messages;  // errors and warnings, in the file's order
};
Compiled compile_text(std::string_view text, const std::string& name = "spec.yaml");
Compiled compile_file(const std::string& path);

struct MeshSettings {
  std::string quality;            // draft, preview or final; empty: the spec's own
  unsigned threads = 0;           // 0: every core
  double time_limit_seconds = 0;  // per item; 0: none
};

// A scene meshed: every item a closed 2-manifold (a timeline's distinct meshes for its frames).
class Meshes {
 public:
  struct Impl;
  explicit Meshes(std::unique_ptr<Impl> impl);
  Meshes(Meshes&&) noexcept;
  Meshes& operator=(Meshes&&) noexcept;
  ~Meshes();
  std::size_t triangles() const;  // over every mesh made
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct Meshed {
  std::optional<Meshes> meshes;  // set when every item meshed
  Status status;                 // the first failure
};
Meshed mesh(const Scene& scene, const MeshSettings& options = {});

// By the file name's extension; an extension no writer has, or a writer that cannot carry
// the scene (a timeline to .gltf), is an invalid_argument with what is supported.
Status write(const Meshes& meshes, const std::string& path);
// A one-file writer ("glb" or "html") to a stream.
Status write(const Meshes& meshes, std::ostream& out, std::string_view format = "glb");

}  // namespace reef
