// The apex fit (detect_apex.cpp).
#include <cmath>

#include <gtest/gtest.h>

#include "detect_fixtures.hpp"
#include "detect_steps.hpp"

namespace telenano::objects {
namespace {

using namespace testing;

surface::HeightMap around_apex(double row, double col, bool cone) {
  surface::HeightMap m = surface::make_height_map(21, 21, 21 * kPx, 21 * kPx);
  for (std::size_t r = 0; r < m.yres; ++r)
    for (std::size_t c = 0; c < m.xres; ++c) {
      const double v = static_cast<double>(r) - row, u = static_cast<double>(c) - col;
      m.set(r, c, cone ? 5e-9 - 1e-9 * std::hypot(u, v) : 5e-9 - 0.1e-9 * (u * u + 2 * v * v + 0.5 * u * v));
    }
  return m;
}

TEST(DetectApex, AParaboloidsVertexIsFoundBetweenPixels) {
  for (const int half : {1, 2}) {
    const surface::HeightMap m = around_apex(10.3, 9.6, false);
    const detail::Apex a = detail::fit_apex(m, 10, 10, half);
    EXPECT_NEAR(a.row, 10.3, 1e-4) << half;
    EXPECT_NEAR(a.col, 9.6, 1e-4) << half;
    EXPECT_NEAR(a.z, 5e-9, 1e-13) << half;
  }
  // Started a pixel and a half away, it moves once.
  const detail::Apex moved = detail::fit_apex(around_apex(10.3, 9.6, false), 12, 8, 1);
  EXPECT_NEAR(moved.row, 10.3, 1e-4);
  EXPECT_NEAR(moved.col, 9.6, 1e-4);
}

TEST(DetectApex, ASharpPeakIsNotOvershot) {
  const surface::HeightMap m = around_apex(10.0, 10.0, true);
  const detail::Apex a = detail::fit_apex(m, 10, 10, 2);
  EXPECT_NEAR(a.row, 10.0, 1e-6);
  EXPECT_NEAR(a.col, 10.0, 1e-6);
  EXPECT_LE(a.z, 5e-9 + 1e-15);
}

TEST(DetectApex, AFlatTopKeepsThePixel) {
  const surface::HeightMap m = surface::make_height_map(9, 9, 9 * kPx, 9 * kPx);
  const detail::Apex a = detail::fit_apex(m, 4, 5, 2);
  EXPECT_EQ(a.row, 4.0);
  EXPECT_EQ(a.col, 5.0);
  EXPECT_EQ(a.z, 0.0);
}

}  // namespace
}  // namespace telenano::objects
