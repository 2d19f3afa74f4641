#include "telenano/gui/scrolling_series.hpp"

#include <gtest/gtest.h>

namespace telenano::gui {
namespace {

TEST(ScrollingSeries, KeepsTheNewestValuesOldestFirstFromTheOffset) {
  ScrollingSeries s(4);
  EXPECT_EQ(s.size(), 0u);
  EXPECT_EQ(s.last(), 0.0f);
  for (float v : {1.0f, 2.0f, 3.0f}) s.push(v);
  EXPECT_EQ(s.size(), 3u);
  EXPECT_EQ(s.oldest(), 0u);
  EXPECT_EQ(s.last(), 3.0f);
  for (float v : {4.0f, 5.0f, 6.0f}) s.push(v);
  ASSERT_EQ(s.size(), 4u);
  // Oldest first from the offset: 3, 4, 5, 6.
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(s.data()[(s.oldest() + i) % s.capacity()], 3.0f + static_cast<float>(i));
  EXPECT_EQ(s.range(), (std::pair<float, float>{3.0f, 6.0f}));
  s.clear();
  EXPECT_EQ(s.size(), 0u);
}

}  // namespace
}  // namespace telenano::gui
