#include "telenano/surface/write_gsf.hpp"

#include <cstring>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/surface/read_gsf.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::surface {
namespace {

TEST(WriteGsf, RoundTripIsExact) {
  HeightMap m = make_steps({});
  m.title = std::string("steps");
  m.xoff = 1.0 / 3.0 * 1e-6;
  m.metadata = {{"Bad=key", "line\nbreak"}};
  const HeightMap r = read_gsf(write_gsf(m), "mem.gsf").channels[0];
  EXPECT_EQ(r.xres, m.xres);
  EXPECT_EQ(r.xreal, m.xreal);  // 17 digits: exact
  EXPECT_EQ(r.xoff, m.xoff);
  EXPECT_EQ(r.title, "steps");
  EXPECT_TRUE(std::equal(r.data.begin(), r.data.end(), m.data.begin()));
  ASSERT_EQ(r.metadata.size(), 1u);
  EXPECT_EQ(r.metadata[0].first, "Bad key");
  EXPECT_EQ(r.metadata[0].second, "line break");
}

TEST(WriteGsf, ARoughSurfaceRoundTripsBitForBit) {
  const HeightMap m = make_rough({});
  const HeightMap r = read_gsf(write_gsf(m), "mem.gsf").channels[0];
  ASSERT_EQ(r.data.size(), m.data.size());
  EXPECT_EQ(std::memcmp(r.data.data(), m.data.data(), m.data.size() * sizeof(Sample)), 0);
}

}  // namespace
}  // namespace telenano::surface
