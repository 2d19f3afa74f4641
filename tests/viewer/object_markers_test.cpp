// The objects' glyphs drawn alone, seen from above on EGL: a sphere as a
// disc of its radius in its colour (orange when highlighted), a rod as a
// capsule, and the model matrices that put them into frame G.
#include "object_markers.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "draw_fixture.hpp"
#include "gl_context.hpp"

namespace telenano::viewer {
namespace {

// A glyph of radius r_G [G units] on the axis a_G..b_G.
ObjectGlyph glyph(const DisplayFrame& frame, const Vec3& a_G, const Vec3& b_G, double r_G) {
  return {frame.to_S(a_G), frame.to_S(b_G), r_G * frame.length, false};
}

TEST(ObjectMarkers, ModelsMapTheUnitShapesOntoTheObjectInG) {
  DisplayFrame frame;
  frame.xreal = 2e-6;
  frame.yreal = 1e-6;
  frame.length = 2e-6;
  frame.z_ref = 1e-9;
  frame.exaggeration = 50.0;
  const Vec3 c(0.5e-6, 0.2e-6, 30e-9);
  const double r = 25e-9;
  const auto apply = [](const Eigen::Matrix4f& m, const Vec3& p) -> Vec3 {
    const Eigen::Matrix4d md = m.cast<double>();
    return md.block<3, 3>(0, 0) * p + md.block<3, 1>(0, 3);
  };
  const Eigen::Matrix4f s = sphere_model(frame, c, r);
  EXPECT_NEAR((apply(s, Vec3::Zero()) - frame.to_G(c)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((apply(s, Vec3::UnitX()) - frame.to_G(c + Vec3(r, 0, 0))).norm(), 0.0, 1e-6);
  // Vertically the frame's exaggeration applies: the sphere sits on the
  // drawn surface where it rests on the sample.
  EXPECT_NEAR((apply(s, -Vec3::UnitZ()) - frame.to_G(c - Vec3(0, 0, r))).norm(), 0.0, 1e-6);

  const Vec3 a(0.2e-6, 0.2e-6, 2e-9), b(0.8e-6, 0.5e-6, 3e-9);
  const Eigen::Matrix4f t = tube_model(frame, a, b, 1e-9);
  EXPECT_NEAR((apply(t, Vec3::Zero()) - frame.to_G(a)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((apply(t, Vec3::UnitZ()) - frame.to_G(b)).norm(), 0.0, 1e-6);
  // The unit circle around the axis has the rod's radius (in S, before the frame's scales).
  const Vec3 side = frame.to_S(apply(t, Vec3::UnitX())) - a;
  EXPECT_NEAR(side.norm(), 1e-9, 1e-12);
  EXPECT_NEAR(side.dot((b - a).normalized()), 0.0, 1e-12);
  EXPECT_EQ(tube_model(frame, a, a, 1e-9), Eigen::Matrix4f::Zero());
}

TEST(ObjectMarkers, ASphereIsADiscOfItsRadiusInItsColour) {
  TELENANO_REQUIRE_GL();
  test::DrawFixture f(test::plane_map(8, 8), 64);
  f.ctx.frame.exaggeration = 1.0;  // the glyphs' heights stay inside the fixture's depth range
  ObjectMarkers markers;
  for (bool highlighted : {false, true}) {
    ObjectGlyph g = glyph(f.ctx.frame, Vec3::Zero(), Vec3::Zero(), 0.25);
    g.highlighted = highlighted;
    f.clear();
    markers.draw(f.ctx, {g}, false);
    const RgbaImage img = f.target.read();
    const Rgb8 c = img.at(32, 32);
    if (highlighted) {
      EXPECT_GT(c.r, c.b + 100) << "orange: " << int(c.r) << "," << int(c.g) << "," << int(c.b);
    } else {
      EXPECT_GT(c.g, c.r + 60) << "teal: " << int(c.r) << "," << int(c.g) << "," << int(c.b);
      EXPECT_GT(c.g, 150);
    }
    // Radius 0.25 in G is 16 px on screen.
    EXPECT_NE(img.at(32 + 14, 32), test::kBackground);
    EXPECT_EQ(img.at(32 + 18, 32), test::kBackground);
    EXPECT_EQ(img.at(32, 32 + 18), test::kBackground);
  }
}

TEST(ObjectMarkers, ARodIsACapsuleAndABadGlyphIsNotDrawn) {
  TELENANO_REQUIRE_GL();
  test::DrawFixture f(test::plane_map(8, 8), 64);
  f.ctx.frame.exaggeration = 1.0;  // the glyphs' heights stay inside the fixture's depth range
  ObjectMarkers markers;
  f.clear();
  markers.draw(f.ctx, {glyph(f.ctx.frame, Vec3(-0.3, 0.0, 0.0), Vec3(0.3, 0.0, 0.0), 0.05)}, true);
  RgbaImage img = f.target.read();
  const int y = f.row(0.0);
  for (double x : {-0.33, -0.2, 0.0, 0.2, 0.33}) EXPECT_NE(img.at(f.column(x), y), test::kBackground) << x;
  EXPECT_EQ(img.at(f.column(0.4), y), test::kBackground) << "beyond the end's cap";
  EXPECT_EQ(img.at(f.column(0.0), f.row(0.1)), test::kBackground) << "beside the rod";

  ObjectGlyph bad = glyph(f.ctx.frame, Vec3::Zero(), Vec3::Zero(), 0.25);
  bad.a_S.x() = std::nan("");
  ObjectGlyph flat = glyph(f.ctx.frame, Vec3::Zero(), Vec3::Zero(), 0.25);
  flat.radius = 0.0;
  f.clear();
  markers.draw(f.ctx, {bad, flat}, true);
  img = f.target.read();
  EXPECT_EQ(img.at(32, 32), test::kBackground);
}

}  // namespace
}  // namespace telenano::viewer
