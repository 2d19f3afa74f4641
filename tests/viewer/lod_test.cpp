#include "telenano/viewer/lod.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace telenano::viewer {
namespace {

DisplayFrame square() {
  DisplayFrame f;
  f.xreal = f.yreal = f.length = 1e-6;
  return f;
}

TEST(Lod, ABigScanGetsAFixedSizeGridOfQuarterOctaveCells) {
  for (std::size_t n : {1024u, 4096u}) {
    const GridChoice g = choose_grid(n, n, {0.0, 0.0, 1.0, 1.0}, kDefaultMaxCells);
    EXPECT_LE(g.cols * g.rows, kDefaultMaxCells * kDefaultMaxCells) << n;
    EXPECT_GE(g.cols * g.rows, kDefaultMaxCells * kDefaultMaxCells / 2) << n;
    EXPECT_NEAR(4.0 * std::log2(g.step), std::round(4.0 * std::log2(g.step)), 1e-9) << n;
    EXPECT_DOUBLE_EQ(g.lod, std::log2(g.step) - 1.0);
    EXPECT_DOUBLE_EQ(g.x0, 0.0);
    EXPECT_DOUBLE_EQ(g.y0, 0.0);
    // The grid reaches the last pixel centre, n - 1, and no cell further.
    EXPECT_GE(g.x0 + g.cols * g.step, static_cast<double>(n - 1)) << n;
    EXPECT_LT(g.x0 + (g.cols - 1) * g.step, static_cast<double>(n - 1)) << n;
  }
}

TEST(Lod, ASmallScanGetsOneVertexPerPixel) {
  const GridChoice g = choose_grid(64, 48, {0.0, 0.0, 1.0, 1.0}, kDefaultMaxCells);
  EXPECT_EQ(g.cols, 63);  // between the 64 pixel centres
  EXPECT_EQ(g.rows, 47);
  EXPECT_DOUBLE_EQ(g.step, 1.0);
  EXPECT_DOUBLE_EQ(g.lod, 0.0);
}

TEST(Lod, AWindowIsCoveredByCellsStartingOnAMultipleOfTheStep) {
  const GridChoice g = choose_grid(4096, 4096, {0.3, 0.4, 0.35, 0.47}, 64);
  EXPECT_LE(g.x0, 0.3 * 4096 - 0.5);
  EXPECT_GE(g.x0 + g.cols * g.step, 0.35 * 4096 - 0.5);
  EXPECT_LE(g.y0, 0.4 * 4096 - 0.5);
  EXPECT_GE(g.y0 + g.rows * g.step, 0.47 * 4096 - 0.5);
  // The first vertex sits on a multiple of the step: it stays put while the view moves a little.
  EXPECT_NEAR(std::remainder(g.x0 / g.step, 1.0), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(g.y0 / g.step, 1.0), 0.0, 1e-9);
  EXPECT_LE(g.cols * g.rows, 64 * 64);
  // Zoomed in, the same budget gives finer cells than the whole scan gets.
  EXPECT_LT(g.step, choose_grid(4096, 4096, {0.0, 0.0, 1.0, 1.0}, 64).step);
}

TEST(Lod, TheDefaultCameraSeesTheWholeScanAndAZoomedOneAPart) {
  const DisplayFrame f = square();
  OrbitCamera c;
  const ViewTransform v = make_view_transform(c, ViewMode::kSurface3d, f, 1024, 768);
  const TexWindow all = visible_window(v, f, -0.2, 0.2);
  EXPECT_DOUBLE_EQ(all.u0, 0.0);
  EXPECT_DOUBLE_EQ(all.u1, 1.0);
  EXPECT_DOUBLE_EQ(all.v0, 0.0);
  EXPECT_DOUBLE_EQ(all.v1, 1.0);
  c.pitch = 1.5;  // nearly straight down
  c.distance = 0.3;
  c.target = {0.2, 0.1, 0.0};
  const ViewTransform z = make_view_transform(c, ViewMode::kSurface3d, f, 1024, 768);
  const TexWindow part = visible_window(z, f, -0.02, 0.02);
  ASSERT_FALSE(part.empty());
  EXPECT_LT(part.u1 - part.u0, 0.4);
  EXPECT_LT(part.v1 - part.v0, 0.4);
  EXPECT_GT(0.7, part.u0);  // the target (u = 0.7, v = 0.6) is inside
  EXPECT_LT(0.7, part.u1);
  EXPECT_GT(0.6, part.v0);
  EXPECT_LT(0.6, part.v1);
  c.target = {5.0, 0.0, 0.0};  // looking at empty space beside the scan
  EXPECT_TRUE(visible_window(make_view_transform(c, ViewMode::kSurface3d, f, 1024, 768), f, -0.02, 0.02).empty());
}

}  // namespace
}  // namespace telenano::viewer
