#include "reef/compiler/api/writers.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>

#include "reef/export/html.hpp"

namespace reef::compiler {

namespace {

std::vector<unsigned char> glb_bytes(const Scene& s) {
  return s.book ? encode_animated_glb(*s.book, s.gltf) : encode_gltf(s.items, s.gltf, true).main;
}

std::vector<FileBytes> encode_glb(const Scene& s, const std::string& path) { return {{path, glb_bytes(s)}}; }

std::vector<FileBytes> encode_gltf_text(const Scene& s, const std::string& path) {
  const std::filesystem::path bin = std::filesystem::path(path).replace_extension(".bin");
  GltfBytes b = encode_gltf(s.items, s.gltf, false, bin.filename().string());
  std::vector<FileBytes> out;
  out.push_back({bin.string(), std::move(b.bin)});
  out.push_back({path, std::move(b.main)});
  return out;
}

// The viewer page around the very .glb the .glb writer makes.
std::vector<FileBytes> encode_page(const Scene& s, const std::string& path) {
  HtmlOptions html;
  html.title = s.title;
  html.generator = s.gltf.generator;
  const std::string page = encode_html(glb_bytes(s), html);
  return {{path, std::vector<unsigned char>(page.begin(), page.end())}};
}

// .obj is not here: it carries neither materials nor animation, and no test reads it back.
constexpr std::array kWriters{
    Writer{".glb", "binary glTF", true, true, true, true, encode_glb, true},
    Writer{".gltf", "glTF text with its .bin beside it", false, true, true, false, encode_gltf_text, true},
    Writer{".html", "a page to look at, three.js inlined, playing a timeline", true, true, true, true, encode_page},
};

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return out;
}

std::string carries(const Writer& w) {
  std::string out;
  const auto add = [&](bool has, const char* what) {
    if (has) out += (out.empty() ? "" : ", ") + std::string(what);
  };
  add(w.several_items, "items");
  add(w.materials, "materials");
  add(w.animation, "animation");
  add(w.single_file, "stdout");
  return out;
}

}  // namespace

std::span<const Writer> writers() { return kWriters; }

const Writer* writer_for_path(const std::string& path) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  for (const Writer& w : kWriters)
    if (w.extension == ext) return &w;
  return nullptr;
}

const Writer* writer_named(std::string_view name) { return writer_for_path("x." + std::string(name)); }

std::string supported_writers(bool (*keep)(const Writer&)) {
  std::string out;
  for (const Writer& w : kWriters)
    if (!keep || keep(w)) out += "\n  " + std::string(w.extension) + "  " + std::string(w.what) + " (" + carries(w) + ")";
  return out;
}

}  // namespace reef::compiler
