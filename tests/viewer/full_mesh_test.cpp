// The full mesh: one vertex per scan pixel holding the scan's height and
// slopes, one triangle pair per cell between pixel centres.
#include "full_mesh.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "draw_fixture.hpp"
#include "gl_context.hpp"

namespace telenano::viewer {
namespace {

TEST(FullMesh, AVertexPerPixelCentreWithItsHeightAndSlopes) {
  const std::size_t w = 8, h = 6;
  const surface::HeightMap map = test::plane_map(w, h);
  const DisplayFrame frame = make_display_frame(map);
  HeightPyramid pyramid;
  pyramid.build(map, frame.z_ref);
  const MeshLayout l = mesh_layout(pyramid, frame);
  ASSERT_EQ(l.w, 8);
  ASSERT_EQ(l.h, 6);
  EXPECT_DOUBLE_EQ(l.dx_G * l.w, 2.0 * frame.half_x());
  EXPECT_DOUBLE_EQ(l.dy_G * l.h, 2.0 * frame.half_y());
  // The plane's slopes in m per G: its rise per pixel over the pixel's width in G.
  const double rise_x = 2e-9 / static_cast<double>(w - 1), rise_y = -0.02e-9;  // map rows run down, mesh rows up
  std::vector<float> row(w * kFloatsPerVertex);
  for (int j = 0; j < l.h; ++j) {
    fill_mesh_row(pyramid, l, j, 0, l.w, row.data());
    for (int i = 0; i < l.w; ++i) {
      const float* v = &row[static_cast<std::size_t>(i) * kFloatsPerVertex];
      EXPECT_FLOAT_EQ(v[0], static_cast<float>((i + 0.5) * l.dx_G - l.half_x));
      EXPECT_FLOAT_EQ(v[1], static_cast<float>((j + 0.5) * l.dy_G - l.half_y));
      EXPECT_EQ(v[2], pyramid.data(0)[static_cast<std::size_t>(j) * w + static_cast<std::size_t>(i)]);
      EXPECT_NEAR(v[2], map.at(h - 1 - static_cast<std::size_t>(j), static_cast<std::size_t>(i)) - frame.z_ref, 1e-15);
      EXPECT_NEAR(v[3], rise_x / l.dx_G, 1e-4 * rise_x / l.dx_G) << i << "," << j;
      EXPECT_NEAR(v[4], rise_y / l.dy_G, 1e-3 * std::abs(rise_y / l.dy_G)) << i << "," << j;
    }
  }
  // A part of a row is the same vertices.
  std::vector<float> part(3 * kFloatsPerVertex);
  fill_mesh_row(pyramid, l, 2, 4, 7, part.data());
  fill_mesh_row(pyramid, l, 2, 0, l.w, row.data());
  for (std::size_t k = 0; k < part.size(); ++k) EXPECT_EQ(part[k], row[4 * kFloatsPerVertex + k]);
}

TEST(FullMesh, DrawsOneTrianglePairPerCellOverTheScan) {
  TELENANO_REQUIRE_GL();
  test::DrawFixture f(test::plane_map(16, 16), 64);
  FullMesh mesh;
  mesh.create(f.pyramid, f.frame);
  f.clear();
  EXPECT_EQ(mesh.draw(f.ctx), 2u * 15 * 15);
  const RgbaImage img = f.target.read();
  // From the first to the last pixel centre, as the grid (columns 2 .. 61 of 64).
  EXPECT_EQ(img.at(1, 32), test::kBackground);
  EXPECT_NE(img.at(2, 32), test::kBackground);
  EXPECT_NE(img.at(61, 32), test::kBackground);
  EXPECT_EQ(img.at(62, 32), test::kBackground);
  EXPECT_LT(img.at(8, 32).r + 40, img.at(56, 32).r) << "the gray rises with the heights";
}

}  // namespace
}  // namespace telenano::viewer
