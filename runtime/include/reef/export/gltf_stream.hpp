#pragma once
// A .glb or .gltf written as its nodes come: each mesh's bytes go to the binary chunk at
// once, so that its caller may free it, and only the records over them (views, accessors
// with their bounds, meshes, nodes) stay until the JSON is written at the end. The file is
// byte for byte what write_gltf writes of the same nodes.
#include <memory>
#include <string>

#include "reef/export/gltf.hpp"
#include "reef/status.hpp"

namespace reef {

class GltfStream {
 public:
  // .gltf text when the path's extension is .gltf in any case, else .glb; "-": a .glb to
  // standard output. Nothing is at `path` (or at a .gltf's .bin) before finish(): the bytes
  // gather in unnamed files in its folder (standard output's in $TMPDIR, else /tmp). A .glb's
  // binary chunk is copied into it at the end: the folder needs room for it twice.
  GltfStream(const std::string& path, const GltfOptions& options);
  ~GltfStream();
  GltfStream(const GltfStream&) = delete;
  GltfStream& operator=(const GltfStream&) = delete;
  // The next node in the file's order. A node that reuses an earlier one's mesh (mesh_of)
  // needs only its own fields: that mesh is already written.
  void add(const NamedMesh& node);
  // The file in place (a .gltf's .bin first), each atomically; the first failure if any
  // (opening the folder, writing). A failure before the first is in place leaves the
  // earlier files as they were; a .gltf that fails after its .bin is in place leaves the
  // new .bin beside the earlier .gltf (two files cannot be replaced in one step).
  Status finish();
  // The first failure so far, or success.
  Status status() const;
  // The file written beside `path` (a .gltf's .bin), or empty.
  std::string companion() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace reef
