#pragma once
// An animated glTF 2.0 binary: a flipbook of meshes whose visibility is keyed by STEP
// scale channels on each mesh node's parent (0 hidden, 1 shown; glTF has no visibility
// channel without KHR_node_visibility), rigid motion as node translation and rotation channels, and one
// animation per named clip. Plays in three.js, model-viewer and Blender.
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "reef/export/gltf.hpp"
#include "reef/mesh/mesh.hpp"
#include "reef/status.hpp"

namespace reef {

struct FlipbookItem {
  std::string name;                     // the item's node
  std::vector<Mesh> meshes;             // the distinct meshes, model units
  std::vector<std::size_t> frame_mesh;  // per frame: which of `meshes` shows
  // Rigid motion per frame (empty: none): the item node's translation (model units) and rotation.
  std::vector<vec3> translation;
  std::vector<glm::dquat> rotation;
};

struct AnimationClip {
  std::string name;
  std::size_t first = 0, last = 0;  // frames, both included; the clip's time starts at 0
};

struct Flipbook {
  std::vector<double> times;  // seconds, one per frame
  std::vector<FlipbookItem> items;
  std::vector<AnimationClip> clips;
};

// The .glb's bytes: float positions and normals (or quantised, GltfOptions::quantise),
// sRGB-to-linear byte colours, laid out as the static export lays them out.
std::vector<unsigned char> encode_animated_glb(const Flipbook& book, const GltfOptions& options);
Status write_animated_glb(const Flipbook& book, const GltfOptions& options, const std::string& path);

}  // namespace reef
