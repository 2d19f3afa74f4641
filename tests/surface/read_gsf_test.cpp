#include "telenano/surface/read_gsf.hpp"

#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "sample_refs.hpp"
#include "samples.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/read_nanoscope.hpp"
#include "telenano/surface/units.hpp"

namespace telenano::surface {
namespace {

TEST(ReadGsf, GwyddionExportMatchesTheTableAndTheNanoscopeData) {
  TELENANO_REQUIRE_SAMPLES(dir);
  const SurfaceFile f = read_gsf_file(dir / "nanoafmr_kpg20080408.ch0.gsf");
  ASSERT_EQ(f.channels.size(), 1u);
  test::expect_channel(f.channels[0], test::kHeight007);
  // The .gsf is Gwyddion's float32 export of the .007: equal within float32.
  const SurfaceFile n = read_nanoscope_file(dir / "nanoafmr_kpg20080408.007");
  test::expect_same_values(f.channels[0], n.channels[0]);
}

std::string header(std::string_view keys) {
  std::string h = "Gwyddion Simple Field 1.0\n" + std::string(keys);
  h.resize((h.size() / 4 + 1) * 4, '\0');
  return h;
}

TEST(ReadGsf, HeaderFieldsUnitsAndDefaults) {
  std::string s = header("XRes = 2\nYRes = 1\nXReal = 4\nXYUnits = nm\nZUnits = nm\nTitle = T\nColour = red\n");
  const float v[2] = {1.5f, -2.0f};
  s.append(reinterpret_cast<const char*>(v), 8);
  const SurfaceFile f = read_gsf(test::to_bytes(s), "m.gsf");
  const HeightMap& m = f.channels[0];
  EXPECT_DOUBLE_EQ(m.xreal, 4e-9);
  EXPECT_DOUBLE_EQ(m.yreal, 1e-9);  // default 1, in nm
  EXPECT_FLOAT_EQ(m.data[0], 1.5e-9f);  // float samples: 1.5 nm to float precision
  EXPECT_EQ(m.title, "T");
  ASSERT_EQ(m.metadata.size(), 1u);
  EXPECT_EQ(m.metadata[0].first, "Colour");
}

TEST(ReadGsf, BadInputIsRefusedWithTheReason) {
  auto expect_error = [](const std::string& s, std::string_view reason) {
    try {
      read_gsf(test::to_bytes(s), "bad.gsf");
      ADD_FAILURE() << "accepted: " << reason;
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
      EXPECT_EQ(e.path(), "bad.gsf");
    }
  };
  expect_error("Gwyddion Simple Field 1.0\nXRes = 2\n", "no NUL");
  expect_error(header("XRes = 2\nYRes = 2\n") + std::string(15, '\0'), "truncated");
  expect_error(header("XRes = 2147483648\nYRes = 1\n"), "XRes");
  expect_error(header("XRes = 65536\nYRes = 65536\n"), "absurd");
  expect_error(header("YRes = 1\n") + std::string(4, '\0'), "XRes or YRes");
  expect_error(header("XRes = 1\nYRes = 1\nXReal = nan\n") + std::string(4, '\0'), "XReal");
  expect_error(header("XRes = 1\nYRes = 1\nXReal = -1\n") + std::string(4, '\0'), "XReal");
  expect_error("Gwyddion Simple Field 2.0\n", "magic");
}

TEST(ReadGsf, NaNsAreReplacedAndCounted) {
  std::string s = header("XRes = 3\nYRes = 1\n");
  const float v[3] = {1.0f, std::numeric_limits<float>::quiet_NaN(), 3.0f};
  s.append(reinterpret_cast<const char*>(v), 12);
  const SurfaceFile f = read_gsf(test::to_bytes(s), "nan.gsf");
  EXPECT_EQ(f.channels[0].data[1], 2.0);
}


// A .gsf of xres x yres float32 values given as bit patterns.
std::vector<std::byte> gsf_of(std::size_t xres, std::size_t yres, const std::vector<std::uint32_t>& bits,
                              std::string_view extra = "") {
  std::string s = header(fmt::format("XRes = {}\nYRes = {}\n{}", xres, yres, extra));
  std::vector<std::byte> out = test::to_bytes(s);
  const auto* b = reinterpret_cast<const std::byte*>(bits.data());
  out.insert(out.end(), b, b + 4 * bits.size());
  return out;
}

// Random finite float32 bit patterns: every exponent (denormals, -0, the
// largest magnitudes), every mantissa.
std::vector<std::uint32_t> random_finite_bits(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint32_t> v(n);
  for (auto& b : v) {
    b = static_cast<std::uint32_t>(rng());
    if ((b & 0x7f800000u) == 0x7f800000u) b &= ~0x00800000u;  // inf/NaN exponent -> finite
  }
  return v;
}

// What the reader must give, computed the plain way: float(double(f) * factor),
// then replace_non_finite.
HeightMap reference(std::size_t xres, std::size_t yres, const std::vector<std::uint32_t>& bits, double factor) {
  HeightMap m = make_height_map(xres, yres, 1.0, 1.0);
  for (std::size_t i = 0; i < bits.size(); ++i) {
    float f;
    std::memcpy(&f, &bits[i], 4);
    m.data[i] = factor != 1.0 ? static_cast<float>(static_cast<double>(f) * factor) : f;
  }
  replace_non_finite(m, "ref.gsf", "gsf");
  return m;
}

void expect_bit_identical(const HeightData& got, const HeightData& want) {
  ASSERT_EQ(got.size(), want.size());
  std::size_t first_diff = got.size();
  for (std::size_t i = 0; i < got.size() && first_diff == got.size(); ++i) {
    if (std::memcmp(&got[i], &want[i], sizeof(Sample)) != 0) first_diff = i;
  }
  EXPECT_EQ(first_diff, got.size()) << "first differing sample " << first_diff;
}

// The vectorised pass against the plain loop: sizes below and above one
// vector step, and 1024 x 1031 (a map of > 4 MiB of samples in the
// huge-page-aligned storage, not a multiple of the vector width).
TEST(ReadGsf, ConversionIsBitIdenticalToThePlainLoop) {
  for (const auto& [xres, yres] : {std::pair<std::size_t, std::size_t>{1, 1}, {7, 3}, {33, 17}, {1024, 1031}}) {
    SCOPED_TRACE(fmt::format("{} x {}", xres, yres));
    const auto bits = random_finite_bits(xres * yres, static_cast<unsigned>(xres));
    expect_bit_identical(read_gsf(gsf_of(xres, yres, bits), "r.gsf").channels[0].data,
                         reference(xres, yres, bits, 1.0).data);
    // ZUnits with a prefix: the factor is applied in the same pass.
    const auto f = read_gsf(gsf_of(xres, yres, bits, "ZUnits = nm\n"), "r.gsf");
    expect_bit_identical(f.channels[0].data, reference(xres, yres, bits, parse_unit("nm").factor).data);
  }
}

TEST(ReadGsf, NonFiniteSamplesAnywhereInALargeMapAreReplaced) {
  const std::size_t xres = 1024, yres = 1031, n = xres * yres;
  auto bits = random_finite_bits(n, 3);
  for (auto& b : bits) b &= 0xbfffffffu;  // |v| < 2: a mean that is not itself inf
  // Head, around 2 MiB of output, the middle, the scalar tail, the last sample.
  for (std::size_t i : {std::size_t{0}, std::size_t{262143}, std::size_t{262144}, n / 2 + 1, n - 3, n - 1}) {
    bits[i] = (i % 2 == 0) ? 0x7fc00000u : 0xff800000u;  // NaN, -inf
  }
  const SurfaceFile f = read_gsf(gsf_of(xres, yres, bits), "nan.gsf");
  expect_bit_identical(f.channels[0].data, reference(xres, yres, bits, 1.0).data);
  ASSERT_FALSE(f.channels[0].metadata.empty());
  EXPECT_EQ(f.channels[0].metadata.back().first, "telenano:non_finite_replaced");
  EXPECT_EQ(f.channels[0].metadata.back().second, "6");
}

TEST(ReadGsf, ReadingIntoAMapReusesItsStorageAndGivesTheSameMap) {
  const std::size_t xres = 1024, yres = 1031;
  const auto bits = random_finite_bits(xres * yres, 5);
  const auto bytes = gsf_of(xres, yres, bits, "XReal = 2\nTitle = Z\nColour = red\n");
  const HeightMap fresh = read_gsf(bytes, "a.gsf").channels[0];

  HeightMap m = make_height_map(2048, 1024, 1.0, 1.0);  // larger: its storage is kept
  m.title = "old";
  m.metadata.emplace_back("old", "1");
  const Sample* storage = m.data.data();
  read_gsf_into(bytes, "a.gsf", m);
  EXPECT_EQ(m.data.data(), storage);
  expect_bit_identical(m.data, fresh.data);
  EXPECT_EQ(m.xres, xres);
  EXPECT_EQ(m.yres, yres);
  EXPECT_EQ(m.xreal, fresh.xreal);
  EXPECT_EQ(m.title, "Z");
  ASSERT_EQ(m.metadata.size(), 1u);
  EXPECT_EQ(m.metadata[0].first, "Colour");
  m.validate("reloaded");

  // A smaller one grows (fresh storage) and reads the same.
  HeightMap small = make_height_map(2, 2, 1.0, 1.0);
  read_gsf_into(bytes, "a.gsf", small);
  expect_bit_identical(small.data, fresh.data);

  // A header error leaves the map as it was.
  std::string bad = header("XRes = 2\nYRes = 2\n") + std::string(15, '\0');
  EXPECT_THROW(read_gsf_into(test::to_bytes(bad), "bad.gsf", m), FormatError);
  EXPECT_EQ(m.data.data(), storage);
  EXPECT_EQ(m.xres, xres);
  expect_bit_identical(m.data, fresh.data);

  // No finite sample: the map becomes empty.
  const std::vector<std::uint32_t> nans(4, 0x7fc00000u);
  EXPECT_THROW(read_gsf_into(gsf_of(2, 2, nans), "nan.gsf", m), FormatError);
  EXPECT_TRUE(m.data.empty());
  EXPECT_EQ(m.xres, 0u);
}

}  // namespace
}  // namespace telenano::surface
