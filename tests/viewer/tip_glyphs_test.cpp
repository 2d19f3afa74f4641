#include "telenano/viewer/tip_glyphs.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace telenano::viewer {
namespace {

TEST(TipGlyphs, ConeLengthGrowsWithTheForce) {
  ForceGlyph linear;
  EXPECT_DOUBLE_EQ(cone_length(linear, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(cone_length(linear, 1e-12), 0.0);  // below the floor: no cone
  EXPECT_NEAR(cone_length(linear, 100e-9), 0.5 * kConeMaxLength, 1e-15);
  EXPECT_DOUBLE_EQ(cone_length(linear, 200e-9), kConeMaxLength);
  EXPECT_DOUBLE_EQ(cone_length(linear, 1e-6), kConeMaxLength);  // clamped at full scale
  EXPECT_DOUBLE_EQ(cone_length(linear, std::nan("")), 0.0);

  ForceGlyph log{ForceScale::kLog, 100e-9, 10e-12};
  EXPECT_DOUBLE_EQ(cone_length(log, 10e-12), kConeMinLength);
  EXPECT_DOUBLE_EQ(cone_length(log, 100e-9), kConeMaxLength);
  // 1 nN is half-way in decades between 10 pN and 100 nN.
  EXPECT_NEAR(cone_length(log, 1e-9), 0.5 * (kConeMinLength + kConeMaxLength), 1e-12);
  EXPECT_GT(cone_length(log, 20e-9), cone_length(log, 10e-9));
}

TEST(TipGlyphs, ConePointsDownForAttractionAndUpForRepulsionOnTheBallsUpperSide) {
  const Vec3 ball{0.1, -0.2, 0.05};
  ForceGlyph g;
  const Cone down = force_cone(ball, {0.0, 0.0, -80e-9}, g);
  ASSERT_TRUE(down.visible);
  EXPECT_LT(down.apex_G.z(), down.base_G.z());  // points down
  EXPECT_NEAR(down.apex_G.z(), ball.z() + kBallRadius + kConeGap, 1e-15);  // its tip over the top of the ball
  EXPECT_NEAR(down.base_G.z() - down.apex_G.z(), cone_length(g, 80e-9), 1e-15);

  const Cone up = force_cone(ball, {0.0, 0.0, 80e-9}, g);
  EXPECT_GT(up.apex_G.z(), up.base_G.z());  // points up
  EXPECT_NEAR(up.base_G.z(), ball.z() + kBallRadius + kConeGap, 1e-15);
  EXPECT_NEAR(up.base_radius, kConeBaseRatio * cone_length(g, 80e-9), 1e-15);

  const Cone side = force_cone(ball, {30e-9, 0.0, 0.0}, g);
  EXPECT_GT(side.apex_G.x(), side.base_G.x());  // lateral: along +x
  EXPECT_NEAR(side.apex_G.z(), ball.z(), 1e-15);

  EXPECT_FALSE(force_cone(ball, {0.0, 0.0, 0.0}, g).visible);  // far away: no force, no cone
}

TEST(TipGlyphs, LinesReachTheSurfaceAndTheAxes) {
  DisplayFrame f;
  f.xreal = 2e-6;
  f.yreal = 1e-6;
  f.length = 2e-6;
  const Vec3 ball{0.1, 0.05, 0.3};
  const TipLines t = tip_lines(f, ball, 0.1, -0.2);
  ASSERT_EQ(t.count, 6);
  EXPECT_EQ(t.segments[0].kind, LineKind::kToSurface);
  EXPECT_EQ(t.segments[0].b_G, (Vec3{0.1, 0.05, 0.1}));
  bool x_axis = false, y_axis = false, z_axis = false;
  for (int i = 1; i < t.count; ++i) {
    const Vec3& b = t.segments[static_cast<std::size_t>(i)].b_G;
    x_axis |= b == Vec3{0.1, -0.25, -0.2};   // x on the x axis (front edge, floor)
    y_axis |= b == Vec3{-0.5, 0.05, -0.2};   // y on the y axis (left edge, floor)
    z_axis |= b == Vec3{-0.5, -0.25, 0.3};   // z on the z axis (corner)
  }
  EXPECT_TRUE(x_axis);
  EXPECT_TRUE(y_axis);
  EXPECT_TRUE(z_axis);
}

}  // namespace
}  // namespace telenano::viewer
