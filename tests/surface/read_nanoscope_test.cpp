#include "telenano/surface/read_nanoscope.hpp"

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "sample_refs.hpp"
#include "samples.hpp"
#include "telenano/core/error.hpp"

namespace telenano::surface {
namespace {

TEST(ReadNanoscope, Version5FileMatchesTheTable) {
  TELENANO_REQUIRE_SAMPLES(dir);
  const SurfaceFile f = read_nanoscope_file(dir / "nanoafmr_kpg20080408.007");
  EXPECT_EQ(f.format, "nanoscope");
  ASSERT_EQ(f.channels.size(), 2u);
  test::expect_channel(f.channels[0], test::kHeight007);
  test::expect_channel(f.channels[1], test::kPhase007);
}

TEST(ReadNanoscope, DamagedFileIsRefusedNamingFileAndReason) {
  TELENANO_REQUIRE_SAMPLES(dir);
  const auto path = dir / "pyspm_bruker_data_header.002";
  try {
    read_nanoscope_file(path);
    FAIL();
  } catch (const FormatError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("data cut off"), std::string::npos) << what;
  }
}

TEST(ReadNanoscope, BottomUpRowsAndSoftScaleInt16) {
  // File rows: bottom row (1, 2) then top row (3, 4).
  const auto bytes = test::nanoscope_file(2, 2, 2, {1, 2, 3, 4}, 2.5, 10.0);
  const HeightMap m = read_nanoscope(bytes, "mem.000").channels[0];
  const double lsb = 2.5 / 65536.0 * 10.0 * 1e-9;
  // Float samples: the product rounded once to float.
  EXPECT_EQ(m.at(0, 0), static_cast<double>(static_cast<float>(3 * lsb)));
  EXPECT_EQ(m.at(1, 1), static_cast<double>(static_cast<float>(2 * lsb)));
  EXPECT_DOUBLE_EQ(m.xreal, 500e-9);
  EXPECT_DOUBLE_EQ(m.yreal, 250e-9);
  EXPECT_EQ(m.title, "Height");
}

TEST(ReadNanoscope, Int32DataOfVersion92AndLater) {
  const auto bytes = test::nanoscope_file(2, 1, 4, {-2000000000, 1 << 30}, 24.576, 70.0);
  const HeightMap m = read_nanoscope(bytes, "mem.spm").channels[0];
  const double lsb = 24.576 / 4294967296.0 * 70.0 * 1e-9;
  // 32-bit counts held by a float's 24-bit mantissa: half an ulp, 2^-24 relative.
  EXPECT_NEAR(m.at(0, 0), -2000000000.0 * lsb, 0x1p-24 * 2000000000.0 * lsb);
  EXPECT_NEAR(m.at(0, 1), 1073741824.0 * lsb, 0x1p-24 * 1073741824.0 * lsb);
}

TEST(ReadNanoscope, EveryTruncationIsRefused) {
  const auto bytes = test::nanoscope_file(4, 4, 2, std::vector<std::int32_t>(16, 7));
  for (std::size_t n : {std::size_t{0}, std::size_t{10}, std::size_t{300}, std::size_t{4096}, bytes.size() - 1}) {
    EXPECT_THROW(read_nanoscope(std::span(bytes).first(n), "cut.000"), FormatError) << n;
  }
}

TEST(ReadNanoscope, AbsurdDimensionsAreRefusedBeforeAllocating) {
  const auto bytes = test::nanoscope_file(2, 2, 2, {1, 2, 3, 4});
  std::string text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  text.replace(text.find("Samps/line: 2"), 13, "Samps/line: 2147483648");
  EXPECT_THROW(read_nanoscope(test::to_bytes(text), "absurd.000"), FormatError);
}

}  // namespace
}  // namespace telenano::surface
