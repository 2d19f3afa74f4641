#include "telenano/surface/format_detect.hpp"

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "samples.hpp"
#include "telenano/surface/file_bytes.hpp"

namespace telenano::surface {
namespace {

Format of(std::string_view s, std::string_view name) { return detect_format(test::to_bytes(s), name).format; }

TEST(FormatDetect, ByContentNotByExtension) {
  EXPECT_EQ(of("GWYP....", "x.txt"), Format::kGwy);
  EXPECT_EQ(of("Gwyddion Simple Field 1.0\nXRes = 1\n", "x.dat"), Format::kGsf);
  EXPECT_EQ(of("\\*File list\r\n", "x.gwy"), Format::kNanoscope);
  EXPECT_EQ(of(":NANONIS_VERSION:\n2\n", "x"), Format::kSxm);
  EXPECT_EQ(of("\x89PNG\r\n\x1a\nxxxx", "x"), Format::kPng);
  EXPECT_EQ(of("1.5 2e-9\n-3 4\n", "x"), Format::kAscii);
  EXPECT_EQ(of("hello world", "x.gwy"), Format::kUnknown);  // extension alone is not enough
  EXPECT_EQ(of("", "x.gsf"), Format::kUnknown);
}

TEST(FormatDetect, RealSamples) {
  TELENANO_REQUIRE_SAMPLES(dir);
  const std::pair<const char*, Format> cases[] = {
      {"nanoafmr_kpg20080408.007", Format::kNanoscope}, {"nanoafmr_kpg20080408.gwy", Format::kGwy},
      {"nanoafmr_kpg20080408.ch0.gsf", Format::kGsf},   {"nanoafmr_kpg20080408.ch0.txt", Format::kAscii},
      {"matlabnanonis_Si_7x7_012.sxm", Format::kSxm},   {"topostats_file_landscape.gwy", Format::kGwy},
      {"pyspm_bruker_data_header.002", Format::kNanoscope}};
  for (const auto& [file, want] : cases) {
    MappedFile f(dir / file);
    EXPECT_EQ(detect_format(f.bytes().first(std::min<std::size_t>(4096, f.bytes().size())), file).format, want) << file;
  }
}

}  // namespace
}  // namespace telenano::surface
