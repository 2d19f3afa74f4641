#include "telenano/viewer/height_pyramid.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace telenano::viewer {
namespace {

surface::HeightMap pattern(std::size_t xres, std::size_t yres) {
  surface::HeightMap m = surface::make_height_map(xres, yres, 1e-6, 1e-6 * static_cast<double>(yres) / static_cast<double>(xres));
  for (std::size_t r = 0; r < yres; ++r)
    for (std::size_t c = 0; c < xres; ++c)
      m.set(r, c, 1e-9 * (std::sin(0.3 * static_cast<double>(c)) + 0.01 * static_cast<double>(r)));
  return m;
}

TEST(HeightPyramid, LevelsHaveOpenGLsSizes) {
  HeightPyramid p;
  p.build(pattern(200, 75), 0.0);
  const int w[] = {200, 100, 50, 25, 12, 6, 3, 1};
  const int h[] = {75, 37, 18, 9, 4, 2, 1, 1};
  ASSERT_EQ(p.levels(), 8);
  for (int k = 0; k < p.levels(); ++k) {
    EXPECT_EQ(p.width(k), w[k]) << k;
    EXPECT_EQ(p.height(k), h[k]) << k;
  }
}

TEST(HeightPyramid, LevelZeroIsTheScanBottomRowFirstMinusTheReference) {
  const surface::HeightMap m = pattern(7, 5);
  HeightPyramid p;
  p.build(m, 2e-9);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 7; ++i)
      EXPECT_FLOAT_EQ(p.data(0)[j * 7 + i], static_cast<float>(m.at(4 - j, i) - 2e-9));
}

TEST(HeightPyramid, EveryLevelKeepsTheMean) {
  // The area-weighted footprints tile each level exactly, odd sizes included.
  HeightPyramid p;
  p.build(pattern(203, 77), 0.0);
  auto mean = [&](int k) {
    double s = 0.0;
    for (int i = 0; i < p.width(k) * p.height(k); ++i) s += p.data(k)[i];
    return s / (p.width(k) * p.height(k));
  };
  for (int k = 1; k < p.levels(); ++k) EXPECT_NEAR(mean(k), mean(0), 1e-14) << k;
}

TEST(HeightPyramid, APatchUpdateEqualsARebuildAndTouchesOnlyItsFootprint) {
  surface::HeightMap m = pattern(300, 260);
  HeightPyramid p;
  p.build(m, 1e-9);
  std::vector<std::vector<float>> before;
  for (int k = 0; k < p.levels(); ++k) before.emplace_back(p.data(k), p.data(k) + p.width(k) * p.height(k));

  const deformation::PixelRect rect{101, 37, 29, 41};  // rows 101..129 from the top, columns 37..77
  for (std::size_t r = rect.row0; r < rect.row0 + rect.rows; ++r)
    for (std::size_t c = rect.col0; c < rect.col0 + rect.cols; ++c) m.set(r, c, m.at(r, c) - 3e-9);
  LevelRects dirty{};
  ASSERT_TRUE(p.update(m, rect, dirty));
  EXPECT_EQ(dirty[0].x, 37);
  EXPECT_EQ(dirty[0].y, 260 - 101 - 29);  // texture rows count from the bottom
  EXPECT_EQ(dirty[0].w, 41);
  EXPECT_EQ(dirty[0].h, 29);

  HeightPyramid fresh;
  fresh.build(m, 1e-9);
  for (int k = 0; k < p.levels(); ++k) {
    const TexelRect& d = dirty[static_cast<std::size_t>(k)];
    for (int j = 0; j < p.height(k); ++j) {
      for (int i = 0; i < p.width(k); ++i) {
        const std::size_t at = static_cast<std::size_t>(j * p.width(k) + i);
        ASSERT_EQ(p.data(k)[at], fresh.data(k)[at]) << "level " << k << " texel " << i << "," << j;
        const bool inside = i >= d.x && i < d.x + d.w && j >= d.y && j < d.y + d.h;
        if (!inside) {
          ASSERT_EQ(p.data(k)[at], before[static_cast<std::size_t>(k)][at]) << "level " << k;
        }
      }
    }
  }
  // The dirty rectangle shrinks with the level: O(patch), not O(scan).
  EXPECT_LE(dirty[1].w, 41 / 2 + 2);
  EXPECT_LE(dirty[3].w, 41 / 8 + 2);
  EXPECT_LE(dirty[3].h, 29 / 8 + 2);
}

TEST(HeightPyramid, EmptyOrMismatchedUpdatesChangeNothing) {
  surface::HeightMap m = pattern(16, 16);
  HeightPyramid p;
  p.build(m, 0.0);
  LevelRects dirty{};
  EXPECT_FALSE(p.update(m, {0, 0, 0, 5}, dirty));
  EXPECT_FALSE(p.update(m, {16, 0, 1, 1}, dirty));
  EXPECT_FALSE(p.update(pattern(8, 8), {0, 0, 1, 1}, dirty));
  EXPECT_TRUE(p.update(m, {14, 14, 10, 10}, dirty));  // clipped to the map
  EXPECT_EQ(dirty[0].w, 2);
  EXPECT_EQ(dirty[0].h, 2);
}

}  // namespace
}  // namespace telenano::viewer
