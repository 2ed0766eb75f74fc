#include "reef/render/gif.hpp"

#include <gif_lib.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "reef/io/atomic_file.hpp"

namespace reef {

namespace {

int append_bytes(GifFileType* gif, const GifByteType* data, int length) {
  auto* out = static_cast<std::vector<unsigned char>*>(gif->UserData);
  out->insert(out->end(), data, data + length);
  return length;
}

}  // namespace

Status write_gif(const std::vector<Image>& frames, double delay_seconds, const std::string& path) {
  if (frames.empty()) return Status::error(StatusCode::io_error, "no frames to write to '" + path + "'");
  const int w = frames.front().width, h = frames.front().height;
  std::vector<unsigned char> bytes;
  int err = 0;
  GifFileType* gif = EGifOpen(&bytes, append_bytes, &err);
  if (!gif) return Status::error(StatusCode::io_error, std::string("giflib: ") + GifErrorString(err));
  auto fail = [&](const char* what) {
    const std::string msg = std::string("giflib: ") + what + ": " + GifErrorString(gif->Error);
    EGifCloseFile(gif, &err);
    return Status::error(StatusCode::io_error, msg);
  };
  EGifSetGifVersion(gif, true);
  if (EGifPutScreenDesc(gif, w, h, 8, 0, nullptr) == GIF_ERROR) return fail("screen");
  // Loop for ever: the NETSCAPE2.0 application extension.
  const GifByteType netscape[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
  const GifByteType loop[] = {1, 0, 0};
  if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(gif, sizeof netscape, netscape) == GIF_ERROR ||
      EGifPutExtensionBlock(gif, sizeof loop, loop) == GIF_ERROR || EGifPutExtensionTrailer(gif) == GIF_ERROR)
    return fail("loop extension");
  const std::size_t n = std::size_t(w) * std::size_t(h);
  std::vector<GifByteType> r(n), g(n), b(n), index(n);
  for (const Image& img : frames) {
    if (img.width != w || img.height != h) return fail("frames of different sizes");
    for (std::size_t i = 0; i < n; ++i) {
      r[i] = img.rgb[3 * i];
      g[i] = img.rgb[3 * i + 1];
      b[i] = img.rgb[3 * i + 2];
    }
    int colours = 256;
    GifColorType palette[256];
    if (GifQuantizeBuffer(unsigned(w), unsigned(h), &colours, r.data(), g.data(), b.data(), index.data(), palette) == GIF_ERROR)
      return fail("quantise");
    ColorMapObject* map = GifMakeMapObject(256, palette);
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.DelayTime = static_cast<int>(std::lround(delay_seconds * 100));
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType ext[4];
    const std::size_t len = EGifGCBToExtension(&gcb, ext);
    bool ok = EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, int(len), ext) != GIF_ERROR &&
              EGifPutImageDesc(gif, 0, 0, w, h, false, map) != GIF_ERROR;
    GifFreeMapObject(map);
    for (int y = 0; ok && y < h; ++y) ok = EGifPutLine(gif, index.data() + std::size_t(y) * std::size_t(w), w) != GIF_ERROR;
    if (!ok) return fail("frame");
  }
  if (EGifCloseFile(gif, &err) == GIF_ERROR) return Status::error(StatusCode::io_error, std::string("giflib: ") + GifErrorString(err));
  return write_file_atomically(path, bytes);
}

}  // namespace reef
