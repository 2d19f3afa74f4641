#include "telenano/viewer/surface_source.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "run_cli.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/write_gsf.hpp"

namespace telenano::viewer {
namespace {

std::filesystem::path temp(const std::string& name) { return ::telenano::test::temp_path("source-" + name); }

std::string error_of(const std::string& spec, int channel = -1) {
  try {
    load_display_surface(spec, channel);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SurfaceSource, LoadsSyntheticSurfacesAndLevelsThem) {
  const surface::HeightMap m = load_display_surface("synthetic:steps,xres=64,yres=32");
  EXPECT_EQ(m.xres, 64u);
  EXPECT_EQ(m.yres, 32u);
  const surface::HeightMap p = load_display_surface("synthetic:steps,xres=64,yres=32", -1, Levelling::kPlane);
  double mean = 0.0;
  for (double v : p.data) mean += v;
  EXPECT_NEAR(mean / static_cast<double>(p.data.size()), 0.0, 1e-18);  // plane levelling leaves zero mean
  EXPECT_EQ(levelling_by_name("lines"), Levelling::kLines);
  EXPECT_EQ(levelling_name(Levelling::kPlane), "plane");
  EXPECT_THROW(levelling_by_name("sphere"), InvalidParameter);
}

TEST(SurfaceSource, ErrorsNameTheFileTheChannelOrTheData) {
  EXPECT_NE(error_of("/nonexistent/scan.gwy").find("/nonexistent/scan.gwy"), std::string::npos);
  const std::string channel = error_of("synthetic:tips,xres=16,yres=16", 3);
  EXPECT_NE(channel.find("--channel"), std::string::npos) << channel;
  EXPECT_NE(channel.find("it has 0"), std::string::npos) << channel;

  surface::HeightMap flat = surface::make_height_map(8, 8, 1e-6, 1e-6);
  const auto file = temp("flat.gsf");
  surface::write_gsf_file(file, flat);
  const std::string constant = error_of(file.string());
  EXPECT_NE(constant.find(file.string()), std::string::npos) << constant;
  EXPECT_NE(constant.find("constant"), std::string::npos) << constant;
  std::filesystem::remove(file);
}

TEST(SurfaceSource, ReportsTheSamplesTheReaderReplaced) {
  surface::HeightMap m = surface::make_height_map(8, 8, 1e-6, 1e-6);
  for (std::size_t i = 0; i < m.data.size(); ++i) m.data[i] = static_cast<surface::Sample>(1e-10 * static_cast<double>(i));
  m.data[9] = std::nan("");
  const auto file = temp("holes.gsf");
  surface::write_gsf_file(file, m);
  std::size_t replaced = 0;
  const surface::HeightMap got = load_display_surface(file.string(), -1, Levelling::kNone, &replaced);
  EXPECT_EQ(replaced, 1u);
  EXPECT_TRUE(std::isfinite(got.data[9]));
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace telenano::viewer
