// The tip's glyphs drawn alone, seen from above on EGL: the ball's two
// colours, the cone, and the two kinds of dotted line.
#include "tip_markers.hpp"

#include <gtest/gtest.h>

#include "draw_fixture.hpp"
#include "gl_context.hpp"

namespace telenano::viewer {
namespace {

TEST(TipMarkers, TheBallIsRedInContactAndBlueOtherwise) {
  TELENANO_REQUIRE_GL();
  test::DrawFixture f(test::plane_map(8, 8), 64);
  TipMarkers markers;
  for (bool contact : {true, false}) {
    f.clear();
    markers.draw_ball(f.ctx, Vec3(0.0, 0.0, 0.0), 0.25, contact);
    const RgbaImage img = f.target.read();
    const Rgb8 centre = img.at(32, 32);
    if (contact) {
      EXPECT_GT(centre.r, centre.g + 100) << int(centre.r) << "," << int(centre.g) << "," << int(centre.b);
      EXPECT_GT(centre.r, centre.b + 100);
    } else {
      EXPECT_GT(centre.b, centre.r + 100) << int(centre.r) << "," << int(centre.g) << "," << int(centre.b);
    }
    // Radius 0.25 in G is 16 px on screen.
    EXPECT_NE(img.at(32 + 14, 32), test::kBackground);
    EXPECT_EQ(img.at(32 + 18, 32), test::kBackground);
    EXPECT_EQ(img.at(2, 2), test::kBackground);
  }
}

TEST(TipMarkers, TheConeSpansFromItsBaseToItsApexAndAHiddenOneIsNotDrawn) {
  TELENANO_REQUIRE_GL();
  test::DrawFixture f(test::plane_map(8, 8), 64);
  TipMarkers markers;
  Cone c;
  c.visible = true;
  c.base_G = {0.0, -0.25, 0.0};  // lying along y, apex up the screen
  c.apex_G = {0.0, 0.25, 0.0};
  c.base_radius = 0.1;
  f.clear();
  markers.draw_cone(f.ctx, c);
  RgbaImage img = f.target.read();
  const Rgb8 mid = img.at(32, 32);
  EXPECT_GT(mid.r, mid.b + 60) << "yellow: " << int(mid.r) << "," << int(mid.g) << "," << int(mid.b);
  EXPECT_GT(mid.g, mid.b + 40);
  EXPECT_NE(img.at(32, 32 + 14), test::kBackground) << "wide near the base";
  EXPECT_NE(img.at(32 + 5, 32 + 14), test::kBackground);
  EXPECT_EQ(img.at(32 + 5, 32 - 14), test::kBackground) << "narrow near the apex";
  EXPECT_EQ(img.at(32, 32 - 18), test::kBackground) << "nothing beyond the apex";
  c.visible = false;
  f.clear();
  markers.draw_cone(f.ctx, c);
  img = f.target.read();
  EXPECT_EQ(img.at(32, 32), test::kBackground);
}

TEST(TipMarkers, DottedLinesInTheirKindsColour) {
  TELENANO_REQUIRE_GL();
  // Zoomed 10x: G's [-0.05, 0.05] across 64 px, a dot period of 0.016 G is 10 px.
  const double zoom = 10.0;
  test::DrawFixture f(test::plane_map(8, 8), 64, zoom);
  TipMarkers markers;
  TipLines lines;
  lines.count = 2;
  lines.segments[0] = {{-0.045, 0.02, 0.0}, {0.045, 0.02, 0.0}, LineKind::kToSurface};
  lines.segments[1] = {{-0.045, -0.02, 0.0}, {0.045, -0.02, 0.0}, LineKind::kToAxis};
  f.clear();
  markers.draw_lines(f.ctx, lines);
  const RgbaImage img = f.target.read();
  for (int s = 0; s < 2; ++s) {
    const int y = f.row(s == 0 ? 0.02 : -0.02, zoom);
    int drawn = 0, gaps = 0;
    Rgb8 colour{};
    for (int x = f.column(-0.04, zoom); x <= f.column(0.04, zoom); ++x) {
      if (img.at(x, y) == test::kBackground) {
        ++gaps;
      } else {
        ++drawn;
        colour = img.at(x, y);
      }
    }
    EXPECT_GT(drawn, 10) << s;
    EXPECT_GT(gaps, 10) << "dotted, not solid: " << s;
    if (s == 0) {
      EXPECT_EQ(colour, (Rgb8{255, 255, 255})) << "to the surface: white";
    } else {
      EXPECT_LT(colour.r, colour.b) << "to the axes: pale blue";
    }
  }
}

}  // namespace
}  // namespace telenano::viewer
