#include "telenano/surface/read_ascii.hpp"

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "sample_refs.hpp"
#include "samples.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/read_nanoscope.hpp"

namespace telenano::surface {
namespace {

TEST(ReadAscii, GwyddionExportWithoutHeader) {
  TELENANO_REQUIRE_SAMPLES(dir);
  AsciiOptions o;
  o.xreal = o.yreal = 1e-6;
  const SurfaceFile f = read_ascii_file(dir / "nanoafmr_kpg20080408.ch0.txt", o);
  const HeightMap& m = f.channels[0];
  EXPECT_EQ(m.xres, 256u);
  EXPECT_EQ(m.yres, 256u);
  // %.5g export: values agree with the .007 to 5 significant digits.
  const HeightMap n = read_nanoscope_file(dir / "nanoafmr_kpg20080408.007").channels[0];
  for (std::size_t i = 0; i < m.data.size(); ++i) ASSERT_NEAR(m.data[i], n.data[i], 5e-5 * std::abs(n.data[i]) + 1e-20);
}

TEST(ReadAscii, HeaderGivesTitleSizesAndUnits) {
  const std::string s = "# Channel: Height\n# Width: 2.000 \xc2\xb5m\n# Height: 1.000 \xc2\xb5m\n# Value units: nm\n1 2\t3\n4 5 6\n";
  const HeightMap m = read_ascii(test::to_bytes(s), "h.txt").channels[0];
  EXPECT_EQ(m.title, "Height");
  EXPECT_DOUBLE_EQ(m.xreal, 2e-6);
  EXPECT_DOUBLE_EQ(m.yreal, 1e-6);
  EXPECT_FLOAT_EQ(static_cast<float>(m.at(1, 2)), 6e-9f);  // float samples
  EXPECT_EQ(m.xres, 3u);
}

TEST(ReadAscii, RaggedRowsAndJunkAreRefused) {
  EXPECT_THROW(read_ascii(test::to_bytes("1 2\n3\n"), "r.txt"), FormatError);
  EXPECT_THROW(read_ascii(test::to_bytes("1 x2\n"), "j.txt"), FormatError);
  EXPECT_THROW(read_ascii(test::to_bytes("\n\n"), "e.txt"), FormatError);
  EXPECT_THROW(read_ascii(test::to_bytes("nan nan\n"), "n.txt"), FormatError);  // nothing finite
  const HeightMap m = read_ascii(test::to_bytes("1 nan 3\n"), "n.txt").channels[0];
  EXPECT_EQ(m.data[1], 2.0);
}

}  // namespace
}  // namespace telenano::surface
