#include "telenano/viewer/palette.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::viewer {
namespace {

TEST(Palette, GrayIsTheLinearGrayLevel) {
  for (std::size_t i = 0; i < kPaletteSize; ++i) {
    const Rgb8 c = palette_table(Palette::kGray)[i];
    EXPECT_EQ(c.r, i);
    EXPECT_EQ(c.g, i);
    EXPECT_EQ(c.b, i);
  }
  EXPECT_EQ(palette_colour(Palette::kGray, 0.5), (Rgb8{128, 128, 128}));  // round(127.5)
  EXPECT_EQ(palette_colour(Palette::kGray, -3.0), (Rgb8{0, 0, 0}));      // clamped
  EXPECT_EQ(palette_colour(Palette::kGray, 7.0), (Rgb8{255, 255, 255}));
  EXPECT_EQ(palette_colour(Palette::kGray, std::nan("")), (Rgb8{0, 0, 0}));
}

TEST(Palette, ViridisEndsAtItsPublishedColours) {
  EXPECT_EQ(palette_table(Palette::kViridis).front(), (Rgb8{0x44, 0x01, 0x54}));
  EXPECT_EQ(palette_table(Palette::kViridis).back(), (Rgb8{0xfd, 0xe7, 0x25}));
}

TEST(Palette, GoldAndAfmhotRiseFromDarkToWhite) {
  for (Palette p : {Palette::kGold, Palette::kAfmhot}) {
    const PaletteTable& t = palette_table(p);
    EXPECT_EQ(t.back(), (Rgb8{255, 255, 255})) << palette_name(p);
    int previous = -1;
    for (const Rgb8& c : t) {  // brightness never falls: heights read in order
      const int sum = c.r + c.g + c.b;
      EXPECT_GE(sum, previous) << palette_name(p);
      previous = sum;
    }
    EXPECT_LT(t.front().r + t.front().g + t.front().b, 60) << palette_name(p);
    EXPECT_GT(t[128].r, t[128].b) << palette_name(p);  // warm in the middle
  }
}

TEST(Palette, NamesRoundTripAndUnknownNamesAreRejected) {
  for (Palette p : all_palettes()) EXPECT_EQ(palette_by_name(palette_name(p)), p);
  EXPECT_EQ(palette_by_name("grey"), Palette::kGray);
  try {
    palette_by_name("rainbow");
    FAIL() << "accepted an unknown palette";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "palette");
    EXPECT_NE(std::string(e.what()).find("viridis"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace telenano::viewer
