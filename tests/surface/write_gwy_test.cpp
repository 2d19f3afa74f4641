#include "telenano/surface/write_gwy.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/surface/read_gwy.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::surface {
namespace {

TEST(WriteGwy, RoundTripIsExact) {
  HeightMap a = make_rough({});
  a.id = 5;
  a.title = std::string("rough \xc2\xb5");
  a.xoff = 1.25e-7;
  a.yoff = -3e-8;
  a.metadata = {{"Operator", "me"}, {"empty", ""}};
  HeightMap b = make_height_map(7, 3, 7e-9, 3e-9);
  b.z_unit = std::string("A");
  b.id = 0;
  for (std::size_t i = 0; i < b.data.size(); ++i) b.data[i] = std::nextafter(static_cast<float>(1e-10 * static_cast<double>(i)), 1.0f);
  const std::vector<HeightMap> in{a, b};
  const SurfaceFile out = read_gwy(write_gwy(in), "mem.gwy");
  ASSERT_EQ(out.channels.size(), 2u);
  const HeightMap& ra = out.channel(5);
  const HeightMap& rb = out.channel(0);
  EXPECT_EQ(ra.title, a.title);
  EXPECT_EQ(ra.xreal, a.xreal);
  EXPECT_EQ(ra.xoff, a.xoff);
  EXPECT_EQ(ra.yoff, a.yoff);
  EXPECT_EQ(ra.metadata, a.metadata);
  EXPECT_TRUE(std::equal(ra.data.begin(), ra.data.end(), a.data.begin()));
  EXPECT_EQ(rb.z_unit, "A");
  EXPECT_TRUE(std::equal(rb.data.begin(), rb.data.end(), b.data.begin()));
  // Channels come back in id order.
  EXPECT_EQ(out.channels[0].id, 0);
}

TEST(WriteGwy, RefusesDuplicateIdsAndInvalidMaps) {
  HeightMap a = make_height_map(2, 2, 1.0, 1.0);
  const std::vector<HeightMap> twice{a, a};
  EXPECT_THROW(write_gwy(twice), InvalidParameter);
  a.data.pop_back();
  EXPECT_THROW(write_gwy(std::span(&a, 1)), InvalidParameter);
  EXPECT_THROW(write_gwy({}), InvalidParameter);
}

}  // namespace
}  // namespace telenano::surface
