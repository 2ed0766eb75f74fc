#pragma once
// A page to look at: one self-contained HTML file with the .glb embedded (base64) and
// three.js, its GLTFLoader and OrbitControls inlined, turnable and zoomable, offline.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "reef/export/gltf.hpp"
#include "reef/status.hpp"

namespace reef {

struct HtmlOptions {
  std::string title = "Reef";           // the caption and the page's title: the spec's name
  std::array<std::uint8_t, 3> background{201, 206, 214};  // sRGB behind the model
  std::string generator = "Reef";
  // The page `reefc watch` serves: with viewer_live.js, which fetches each model from the
  // server (pass no .glb bytes); a written page (false) fetches nothing.
  bool live = false;
};

// The page around these .glb bytes.
std::string encode_html(std::span<const unsigned char> glb, const HtmlOptions& options);

// Encodes the .glb as write_gltf would and writes the page atomically.
Status write_html(const std::vector<NamedMesh>& nodes, const GltfOptions& gltf, const HtmlOptions& options,
                  const std::string& path);

// RFC 4648 base64 with padding, in lines of 76 characters.
std::string base64_lines(std::span<const unsigned char> bytes);

// The inlined three.js's REVISION, e.g. "111".
std::string three_js_revision();

}  // namespace reef
