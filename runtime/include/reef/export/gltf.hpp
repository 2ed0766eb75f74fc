#pragma once
// glTF 2.0 in and out (.glb, or .gltf with a .bin beside it): the one door to tinygltf.
#include <map>
#include <string>
#include <vector>

#include "reef/mesh/mesh.hpp"
#include "reef/status.hpp"

namespace reef {

struct NamedMesh {
  std::string name;  // the glTF node's name: the creature's
  Mesh mesh;         // model units
};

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

// Reads every mesh node back (in metres, each moved by its own node's transform, so that
// quantised positions are dequantised); for previews and independent checks.
Status read_gltf(const std::string& path, std::vector<NamedMesh>& out);

}  // namespace reef
