// The LOD grid's triangles, and the grid drawn over the scan on EGL.
#include "surface_grid.hpp"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "draw_fixture.hpp"
#include "gl_context.hpp"

namespace telenano::viewer {
namespace {

TEST(CellTriangles, TwoCounterClockwiseTrianglesCoverEachCell) {
  const int cols = 3, rows = 2;
  const std::vector<std::uint32_t> idx = cell_triangles(cols, rows);
  ASSERT_EQ(idx.size(), 6u * cols * rows);
  const auto x = [&](std::uint32_t v) { return static_cast<int>(v % (cols + 1)); };
  const auto y = [&](std::uint32_t v) { return static_cast<int>(v / (cols + 1)); };
  for (int cell = 0; cell < cols * rows; ++cell) {
    const int i = cell % cols, j = cell / cols;
    std::set<std::uint32_t> corners;
    for (int t = 0; t < 2; ++t) {
      const std::uint32_t* tri = &idx[static_cast<std::size_t>(6 * cell + 3 * t)];
      for (int k = 0; k < 3; ++k) {
        EXPECT_LT(tri[k], static_cast<std::uint32_t>((cols + 1) * (rows + 1)));
        EXPECT_TRUE(x(tri[k]) == i || x(tri[k]) == i + 1) << cell;
        EXPECT_TRUE(y(tri[k]) == j || y(tri[k]) == j + 1) << cell;
        corners.insert(tri[k]);
      }
      // Counter-clockwise with x right and y up: a positive signed area.
      const int area = (x(tri[1]) - x(tri[0])) * (y(tri[2]) - y(tri[0])) - (x(tri[2]) - x(tri[0])) * (y(tri[1]) - y(tri[0]));
      EXPECT_GT(area, 0) << cell;
    }
    EXPECT_EQ(corners.size(), 4u) << "cell " << cell << " is covered by its own four corners";
  }
  EXPECT_TRUE(cell_triangles(0, 5).empty());
  EXPECT_TRUE(cell_triangles(4, 0).empty());
}

TEST(SurfaceGrid, DrawsTwoTrianglesPerCellFromTheFirstToTheLastPixelCentre) {
  TELENANO_REQUIRE_GL();
  // 16 x 16 px seen from above on 64 x 64: the scan's pixel centres run from
  // 0.5/16 to 15.5/16 of its width, the target's columns 2 .. 61.
  test::DrawFixture f(test::plane_map(16, 16), 64);
  SurfaceGrid grid;
  GridChoice g;
  g.cols = g.rows = 15;
  f.clear();
  EXPECT_EQ(grid.draw(f.ctx, g), 2u * 15 * 15);
  const RgbaImage img = f.target.read();
  for (int y : {2, 32, 61}) {
    EXPECT_EQ(img.at(1, y), test::kBackground) << y;
    EXPECT_NE(img.at(2, y), test::kBackground) << y;
    EXPECT_NE(img.at(61, y), test::kBackground) << y;
    EXPECT_EQ(img.at(62, y), test::kBackground) << y;
  }
  EXPECT_EQ(img.at(32, 1), test::kBackground);
  EXPECT_NE(img.at(32, 2), test::kBackground);
  EXPECT_NE(img.at(32, 61), test::kBackground);
  EXPECT_EQ(img.at(32, 62), test::kBackground);
  // The heights rise along x: so does the gray (lit from straight above).
  EXPECT_LT(img.at(8, 32).r + 40, img.at(56, 32).r);

  // A coarser grid over the same span: fewer triangles, the same coverage.
  g.cols = g.rows = 5;
  g.step = 3.0;
  g.lod = 0.5;
  f.clear();
  EXPECT_EQ(grid.draw(f.ctx, g), 2u * 5 * 5);
  const RgbaImage coarse = f.target.read();
  EXPECT_EQ(coarse.at(1, 32), test::kBackground);
  EXPECT_NE(coarse.at(2, 32), test::kBackground);
  EXPECT_NE(coarse.at(61, 32), test::kBackground);
  EXPECT_EQ(coarse.at(62, 32), test::kBackground);
}

}  // namespace
}  // namespace telenano::viewer
