#include "telenano/surface/read_gwy.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "sample_refs.hpp"
#include "samples.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/read_nanoscope.hpp"
#include "telenano/surface/write_gwy.hpp"

namespace telenano::surface {
namespace {

TEST(ReadGwy, NanoscopeConversionMatchesTheTable) {
  TELENANO_REQUIRE_SAMPLES(dir);
  const SurfaceFile f = read_gwy_file(dir / "nanoafmr_kpg20080408.gwy");
  EXPECT_EQ(f.format, "gwy");
  ASSERT_EQ(f.channels.size(), 2u);
  test::expect_channel(f.channels[0], test::kHeight007);
  test::expect_channel(f.channels[1], test::kPhase007);
}

TEST(ReadGwy, EqualsOurNanoscopeReaderSampleForSample) {
  TELENANO_REQUIRE_SAMPLES(dir);
  // Gwyddion wrote the .gwy from the .007: same values, same row order.
  const SurfaceFile g = read_gwy_file(dir / "nanoafmr_kpg20080408.gwy");
  const SurfaceFile n = read_nanoscope_file(dir / "nanoafmr_kpg20080408.007");
  test::expect_same_values(n.channels[0], g.channels[0], 1e-12);
  test::expect_same_values(n.channels[1], g.channels[1], 1e-12);
}

TEST(ReadGwy, LandscapeHasChannelIdThreeAndNonSquarePixels) {
  TELENANO_REQUIRE_SAMPLES(dir);
  const SurfaceFile f = read_gwy_file(dir / "topostats_file_landscape.gwy");
  ASSERT_EQ(f.channels.size(), 1u);
  test::expect_channel(f.channels[0], test::kLandscape);
  EXPECT_NE(f.channels[0].dx(), f.channels[0].dy());
}

std::vector<std::byte> small_gwy() {
  HeightMap m = make_height_map(3, 2, 3e-6, 2e-6);
  m.data = {1, 2, 3, 4, 5, 6};
  return write_gwy(std::span(&m, 1));
}

TEST(ReadGwy, EveryTruncationIsAFormatErrorNamingTheFile) {
  const auto bytes = small_gwy();
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    try {
      read_gwy(std::span(bytes).first(n), "cut.gwy");
      ADD_FAILURE() << "accepted " << n << " bytes";
    } catch (const FormatError& e) {
      EXPECT_EQ(e.path(), "cut.gwy");
    }
  }
}

TEST(ReadGwy, WrongSizesAndAbsurdDimensionsAreRefused) {
  auto bytes = small_gwy();
  const auto pos = std::search(bytes.begin(), bytes.end(), "xres", "xres" + 5,
                               [](std::byte b, char c) { return b == std::byte(c); });
  ASSERT_NE(pos, bytes.end());
  const std::int32_t huge = 0x7fffffff;  // xres 2^31 - 1
  std::memcpy(&*(pos + 6), &huge, 4);
  try {
    read_gwy(bytes, "absurd.gwy");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("absurd"), std::string::npos) << e.what();
  }
  const std::int32_t four = 4;  // data no longer xres*yres
  std::memcpy(&*(pos + 6), &four, 4);
  EXPECT_THROW(read_gwy(bytes, "wrong.gwy"), FormatError);
}

// Gwyddion's doubles become float samples: a value beyond float's range would
// be inf, and is replaced by the mean like a NaN, and counted.
TEST(ReadGwy, DoublesBeyondFloatRangeAndNaNsAreReplacedByTheMean) {
  HeightMap m = make_height_map(2, 2, 1e-6, 1e-6);
  m.data = {1.25f, 2.5f, 3.75f, 0.5f};
  auto bytes = write_gwy(std::span(&m, 1));
  auto put = [&](double old_value, double new_value) {
    std::byte pattern[8];
    std::memcpy(pattern, &old_value, 8);
    const auto at = std::search(bytes.begin(), bytes.end(), pattern, pattern + 8);
    ASSERT_NE(at, bytes.end());
    std::memcpy(&*at, &new_value, 8);
  };
  put(2.5, 1e39);
  put(0.5, std::nan(""));
  const HeightMap r = read_gwy(bytes, "wide.gwy").channels[0];
  const double mean = (1.25 + 3.75) / 2;
  EXPECT_EQ(r.data[0], 1.25f);
  EXPECT_EQ(r.data[1], static_cast<float>(mean));
  EXPECT_EQ(r.data[2], 3.75f);
  EXPECT_EQ(r.data[3], static_cast<float>(mean));
  ASSERT_FALSE(r.metadata.empty());
  EXPECT_EQ(r.metadata.back().first, "telenano:non_finite_replaced");
  EXPECT_EQ(r.metadata.back().second, "2");
}

TEST(ReadGwy, GarbageAndOldFormatAreRefused) {
  const std::string junk = "GWYO....";
  EXPECT_THROW(read_gwy(std::as_bytes(std::span(junk)), "old.gwy"), FormatError);
  EXPECT_EQ(detect_gwy(std::as_bytes(std::span(junk))), 60);
  EXPECT_THROW(read_gwy({}, "empty.gwy"), FormatError);
}

}  // namespace
}  // namespace telenano::surface
