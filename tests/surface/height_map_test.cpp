#include "telenano/surface/height_map.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::surface {
namespace {

TEST(HeightMap, PixelCentresFollowFrameS) {
  HeightMap m = make_height_map(4, 2, 4e-6, 1e-6);
  EXPECT_DOUBLE_EQ(m.dx(), 1e-6);
  EXPECT_DOUBLE_EQ(m.dy(), 0.5e-6);
  EXPECT_DOUBLE_EQ(m.x_of_col(0), 0.5e-6);
  EXPECT_DOUBLE_EQ(m.x_of_col(3), 3.5e-6);
  // Row 0 is the top row: its centre is the highest y.
  EXPECT_DOUBLE_EQ(m.y_of_row(0), 0.75e-6);
  EXPECT_DOUBLE_EQ(m.y_of_row(1), 0.25e-6);
}

TEST(HeightMap, ZRangeSkipsNonFinite) {
  HeightMap m = make_height_map(3, 1, 1.0, 1.0);
  m.data = {2.0, std::numeric_limits<double>::quiet_NaN(), -1.0};
  const auto [lo, hi] = m.z_range();
  EXPECT_EQ(lo, -1.0);
  EXPECT_EQ(hi, 2.0);
}

TEST(HeightMap, ValidateNamesTheField) {
  HeightMap m = make_height_map(2, 2, 1.0, 1.0);
  m.data.pop_back();
  try {
    m.validate("scan");
    FAIL() << "no throw";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "scan.data.size");
  }
  m = make_height_map(2, 2, 1.0, 1.0);
  m.xreal = -1.0;
  EXPECT_THROW(m.validate("scan"), InvalidParameter);
}

TEST(HeightMap, AbsurdSizesAreRefused) {
  EXPECT_THROW(make_height_map(0, 1, 1.0, 1.0), InvalidParameter);
  EXPECT_THROW(make_height_map(std::size_t{1} << 31, 1, 1.0, 1.0), InvalidParameter);
  EXPECT_THROW(make_height_map(1 << 15, 1 << 15, 1.0, 1.0), InvalidParameter);
}

TEST(HeightMap, ChannelLookup) {
  SurfaceFile f;
  f.channels.push_back(make_height_map(1, 1, 1.0, 1.0));
  f.channels.back().id = 3;
  EXPECT_EQ(&f.channel(3), &f.channels[0]);
  EXPECT_THROW(f.channel(0), InvalidParameter);
}

TEST(HeightMap, NonFiniteValuesAreReplacedByTheMean) {
  HeightMap m = make_height_map(4, 1, 1.0, 1.0);
  m.data = {1.0f, std::numeric_limits<float>::quiet_NaN(), 3.0f, std::numeric_limits<float>::infinity()};
  EXPECT_EQ(replace_non_finite(m, "f", "x"), 2u);
  EXPECT_EQ(m.data[1], 2.0);
  EXPECT_EQ(m.data[3], 2.0);
  ASSERT_FALSE(m.metadata.empty());
  EXPECT_EQ(m.metadata.back().second, "2");
  m.data.assign(4, std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(replace_non_finite(m, "f", "x"), FormatError);
}

}  // namespace
}  // namespace telenano::surface
