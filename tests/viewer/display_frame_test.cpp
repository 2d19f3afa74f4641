#include "telenano/viewer/display_frame.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::viewer {
namespace {

// Ramp step [m]: ~0.93 nm, a power of two so that every sample is exact in float.
constexpr double kStep = 0x1p-30;

surface::HeightMap ramp(std::size_t xres, std::size_t yres, double xreal, double yreal) {
  surface::HeightMap m = surface::make_height_map(xres, yres, xreal, yreal);
  for (std::size_t i = 0; i < m.data.size(); ++i) m.data[i] = static_cast<surface::Sample>(kStep * static_cast<double>(i));
  return m;
}

TEST(DisplayFrame, MapsTheScanCentreToTheOriginAndTheLongerSideToOne) {
  const surface::HeightMap m = ramp(4, 2, 10e-6, 5e-6);
  const DisplayFrame f = make_display_frame(m);
  EXPECT_DOUBLE_EQ(f.length, 10e-6);
  EXPECT_DOUBLE_EQ(f.half_x(), 0.5);
  EXPECT_DOUBLE_EQ(f.half_y(), 0.25);
  EXPECT_DOUBLE_EQ(f.z_ref, 3.5 * kStep);  // middle of 0 .. 7 steps
  const Vec3 c = f.to_G({5e-6, 2.5e-6, 3.5 * kStep});
  EXPECT_NEAR(c.norm(), 0.0, 1e-15);
  const Vec3 corner = f.to_G({0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(corner.x(), -0.5);
  EXPECT_DOUBLE_EQ(corner.y(), -0.25);
  const Vec3 p_S{1.25e-6, 4e-6, 6e-9};
  EXPECT_NEAR((f.to_S(f.to_G(p_S)) - p_S).norm(), 0.0, 1e-18);
}

TEST(DisplayFrame, AutomaticExaggerationShowsTheReliefAsAQuarterOfTheScan) {
  const surface::HeightMap m = ramp(4, 4, 1e-6, 1e-6);  // 15 steps (14 nm) of relief on 1 um
  const DisplayFrame f = make_display_frame(m);
  const double top = f.to_G({0.0, 0.0, 15 * kStep}).z(), bottom = f.to_G({0.0, 0.0, 0.0}).z();
  EXPECT_NEAR(top - bottom, kAutoRelief, 1e-12);
  const DisplayFrame g = make_display_frame(m, 2.0);
  EXPECT_DOUBLE_EQ(g.exaggeration, 2.0);
  EXPECT_THROW(make_display_frame(m, -1.0), InvalidParameter);
}

std::string displayable_error(const surface::HeightMap& m) {
  try {
    check_displayable(m, "surface");
  } catch (const InvalidParameter& e) {
    return e.what();
  }
  return "";
}

TEST(DisplayFrame, EmptyConstantOrNonFiniteMapsAreRejectedByName) {
  surface::HeightMap empty;
  EXPECT_NE(displayable_error(empty).find("surface.xres"), std::string::npos) << displayable_error(empty);

  surface::HeightMap flat = surface::make_height_map(8, 8, 1e-6, 1e-6);
  EXPECT_NE(displayable_error(flat).find("constant"), std::string::npos) << displayable_error(flat);

  surface::HeightMap holes = ramp(8, 4, 1e-6, 1e-6);
  holes.set(2, 5, std::nan(""));
  const std::string why = displayable_error(holes);
  EXPECT_NE(why.find("surface.data"), std::string::npos) << why;
  EXPECT_NE(why.find("row 2, column 5"), std::string::npos) << why;

  surface::HeightMap pixels = ramp(8, 4, 1e-6, 1e-6);
  pixels.xy_unit = "px";
  EXPECT_NE(displayable_error(pixels).find("surface.xy_unit"), std::string::npos);

  EXPECT_EQ(displayable_error(ramp(8, 4, 1e-6, 1e-6)), "");
}

}  // namespace
}  // namespace telenano::viewer
