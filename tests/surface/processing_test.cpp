#include "telenano/surface/processing.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::surface {
namespace {

TEST(Processing, PlaneLevelRemovesAnExactPlane) {
  HeightMap m = make_height_map(20, 10, 2e-6, 1e-6);
  for (std::size_t r = 0; r < m.yres; ++r)
    for (std::size_t c = 0; c < m.xres; ++c) m.set(r, c, 1e-9 + 0.01 * m.x_of_col(c) - 0.02 * m.y_of_row(r));
  const Plane p = level_plane(m);
  // Heights up to 3e-8 m stored as float: half an ulp is 2^-25 * 3e-8 = 9e-16 m,
  // which over the 2 um scan is a 1e-9 relative slope error at most.
  EXPECT_NEAR(p.bx, 0.01, 1e-10);
  EXPECT_NEAR(p.by, -0.02, 2e-10);
  EXPECT_NEAR(p.a, 1e-9, 1e-16);
  for (double v : m.data) EXPECT_NEAR(v, 0.0, 2e-15);
}

TEST(Processing, FlattenLinesRemovesRowOffsets) {
  HeightMap m = make_height_map(5, 3, 1.0, 1.0);
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 5; ++c) m.set(r, c, 10.0 * static_cast<double>(r) + (c == 2 ? 100.0 : 0.0));
  flatten_lines(m, LineMethod::kMedian);
  for (std::size_t r = 0; r < 3; ++r) EXPECT_EQ(m.at(r, 0), 0.0);  // the outlier does not move the median
  EXPECT_EQ(m.at(1, 2), 100.0);
}

TEST(Processing, CropMovesOffsetsAndResampleKeepsTheArea) {
  const HeightMap m = make_steps({.xres = 40, .yres = 20, .xreal = 4e-7, .yreal = 2e-7});
  const HeightMap c = crop(m, 10, 5, 20, 10);
  EXPECT_DOUBLE_EQ(c.xreal, 2e-7);
  EXPECT_DOUBLE_EQ(c.xoff, 1e-7);
  EXPECT_DOUBLE_EQ(c.yoff, 5e-8);
  EXPECT_EQ(c.at(0, 0), m.at(5, 10));
  EXPECT_THROW(crop(m, 30, 0, 20, 1), InvalidParameter);
  const HeightMap r = resample(m, 80, 40, Interpolation::kBilinear);
  EXPECT_EQ(r.xreal, m.xreal);
  // Same size resample is the identity.
  const HeightMap same = resample(m, 40, 20);
  for (std::size_t i = 0; i < m.data.size(); ++i) EXPECT_NEAR(same.data[i], m.data[i], 1e-24);
}

}  // namespace
}  // namespace telenano::surface
