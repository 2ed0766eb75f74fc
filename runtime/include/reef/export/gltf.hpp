#pragma once
// glTF 2.0 in and out (.glb, or .gltf with a .bin beside it): the one door to tinygltf.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "reef/mesh/mesh.hpp"
#include "reef/status.hpp"

namespace reef {

struct NamedMesh {
  std::string name;  // the glTF node's name: the creature's
  Mesh mesh;         // model units
  // Node reuse: an earlier node of the same list whose glTF mesh this node shows (its own
  // `mesh` then empty), and where the node puts its mesh (model units; none: in place).
  std::optional<std::size_t> mesh_of = std::nullopt;
  std::optional<mat4> placement = std::nullopt;
  std::map<std::string, std::string> extras = {};  // the node's glTF extras (a shard's item)
};

// The mesh moved by an affine map (normals by its inverse transpose).
Mesh moved_mesh(Mesh mesh, const mat4& placement);
// Node i's mesh where its node puts it (model units): its own or the one it reuses, moved
// by its placement.
Mesh placed_mesh(const std::vector<NamedMesh>& nodes, std::size_t i);

struct GltfOptions {
  double metres_per_unit = 0.01;              // glTF is always metres, +Y up
  std::string generator = "Reef";             // asset.generator
  std::map<std::string, std::string> extras;  // asset.extras: spec hash, seed, quality
  double roughness = 0.45;                    // wet skin: glossy, not mirror-like
  bool transmission = false;                  // KHR_materials_transmission for translucent tissue
  double transmission_factor = 0.3;
  // KHR_mesh_quantization (required when on): int16 positions dequantised by their mesh
  // node's translation and uniform scale, int8 normalised normals; shared vertices stay shared.
  bool quantise = false;
};

// The file's bytes; .glb when binary, else the .gltf JSON referring to `bin_uri`.
struct GltfBytes {
  std::vector<unsigned char> main;
  std::vector<unsigned char> bin;  // only for .gltf
};
GltfBytes encode_gltf(const std::vector<NamedMesh>& nodes, const GltfOptions& options, bool binary,
                      const std::string& bin_uri = "");

// Picks .glb or .gltf by the path's extension and writes atomically.
Status write_gltf(const std::vector<NamedMesh>& nodes, const GltfOptions& options, const std::string& path);

// A .glb that encode_gltf wrote, read back to be assembled with others (assemble_gltf):
// its asset's generator and extras and each node's extras (the string values).
struct GltfPart {
  std::string generator;
  std::map<std::string, std::string> extras;
  std::vector<std::map<std::string, std::string>> node_extras;
  std::shared_ptr<const void> model;  // what was read, for assemble_gltf
};
// invalid_argument when the bytes are no glTF binary.
Status read_gltf_part(const std::vector<unsigned char>& glb, GltfPart& out);

// Node `node` of part `part`.
struct GltfPick {
  std::size_t part = 0, node = 0;
};
// The picked nodes in their order as one file, with `generator` and `extras` for the asset
// and no node extras: byte for byte what encode_gltf writes of the same nodes' meshes (a mesh
// that nodes of one part share is written once, where its first pick falls).
GltfBytes assemble_gltf(const std::vector<GltfPart>& parts, const std::vector<GltfPick>& picks, const std::string& generator,
                        const std::map<std::string, std::string>& extras, bool binary, const std::string& bin_uri = "");

// Reads every mesh node back (in metres, each moved by its own node's transform, so that
// quantised positions are dequantised); for previews and independent checks.
Status read_gltf(const std::string& path, std::vector<NamedMesh>& out);

}  // namespace reef
