#include "reef/render/render.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "reef/mesh/mesh_tree.hpp"

namespace reef {
namespace {

Mesh sphere() {
  Tree t;
  Node n;
  n.data = Point{{0, 0, 0}, {Kernel::wyvill, 1.0}};
  n.colour = Colour{0.9, 0.3, 0.1};
  t.set_root(t.add(n));
  t.finalise();
  MeshResult r = mesh_tree(t, t.root(), MeshOptions{});
  EXPECT_TRUE(r.status.ok());
  return r.mesh;
}

bool is_background(const Image& img, int x, int y) {
  return img.pixel(x, y) == background_at(y, img.height);
}

TEST(Render, ModelCoversTheCentreAndNotTheCorners) {
  const Mesh m = sphere();
  RenderSettings s;
  s.width = 200;
  s.height = 120;
  s.view = View::front;
  const Image img = render(std::span(&m, 1), s);
  ASSERT_EQ(img.width, 200);
  ASSERT_EQ(img.height, 120);
  ASSERT_EQ(img.rgb.size(), 200u * 120u * 3u);
  EXPECT_FALSE(is_background(img, 100, 60));
  EXPECT_TRUE(is_background(img, 1, 1));
  EXPECT_TRUE(is_background(img, 198, 118));
  // The sphere's silhouette: a disk of radius 0.92 * 60 pixels around the centre.
  int covered = 0, outside_covered = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const double r = std::hypot(x + 0.5 - 100, y + 0.5 - 60);
      const bool bg = is_background(img, x, y);
      if (r < 0.85 * 0.92 * 60) covered += bg ? 0 : 1;
      if (r > 1.1 * 0.92 * 60) outside_covered += bg ? 0 : 1;
    }
  EXPECT_GT(covered, 3000);
  EXPECT_EQ(outside_covered, 0);
  // The model's colour shows: more red than blue where lit.
  const auto px = img.pixel(100, 50);
  EXPECT_GT(px[0], px[2]);
}

TEST(Render, SheetHasFourNonEmptyViews) {
  const Mesh m = sphere();
  RenderSettings s;
  s.width = 256;
  s.height = 256;
  s.sheet = true;
  const Image img = render(std::span(&m, 1), s);
  for (int qy = 0; qy < 2; ++qy)
    for (int qx = 0; qx < 2; ++qx) EXPECT_FALSE(is_background(img, 64 + 128 * qx, 64 + 128 * qy)) << qx << "," << qy;
}

TEST(Render, WritesAPng) {
  const Mesh m = sphere();
  RenderSettings s;
  s.width = 64;
  s.height = 48;
  const std::string path = (std::filesystem::temp_directory_path() / "reef_render_test.png").string();
  ASSERT_TRUE(write_png(render(std::span(&m, 1), s), path).ok());
  std::ifstream in(path, std::ios::binary);
  char sig[8];
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
}

}  // namespace
}  // namespace reef
