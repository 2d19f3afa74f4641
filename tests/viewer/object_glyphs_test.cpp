#include "telenano/viewer/object_glyphs.hpp"

#include <gtest/gtest.h>

#include "telenano/viewer/display_frame.hpp"

namespace telenano::viewer {
namespace {

TEST(ObjectGlyphs, OneGlyphPerObjectSpheresFirst) {
  objects::Scene s;
  s.rods.push_back({Vec3(1e-7, 2e-7, 1e-9), Vec3(5e-7, 2e-7, 1e-9), 1e-9, "cnt"});
  s.spheres.push_back({Vec3(3e-7, 4e-7, 25e-9), 25e-9, "gold"});
  const std::vector<ObjectGlyph> g = object_glyphs(s);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].a_S, s.spheres[0].centre_S);
  EXPECT_EQ(g[0].b_S, s.spheres[0].centre_S);
  EXPECT_EQ(g[0].radius, 25e-9);
  EXPECT_EQ(g[1].a_S, s.rods[0].end0_S);
  EXPECT_EQ(g[1].b_S, s.rods[0].end1_S);
  EXPECT_EQ(g[1].radius, 1e-9);
  EXPECT_FALSE(g[0].highlighted || g[1].highlighted);
}

TEST(ObjectGlyphs, TheAutomaticExaggerationCountsTheObjectsTops) {
  // A 1 um scan with 2 nm of relief, and a 50 nm sphere resting at 0.
  surface::HeightMap m = surface::make_height_map(8, 8, 1e-6, 1e-6);
  m.set(0, 0, 2e-9);
  EXPECT_DOUBLE_EQ(auto_exaggeration(m, {}), make_display_frame(m).exaggeration);
  const ObjectGlyph tall{Vec3(5e-7, 5e-7, 25e-9), Vec3(5e-7, 5e-7, 25e-9), 25e-9, false};
  EXPECT_NEAR(auto_exaggeration(m, {tall}), kAutoRelief * 1e-6 / 50e-9, 1e-9);
  // An object below the relief's top changes nothing.
  const ObjectGlyph low{Vec3(5e-7, 5e-7, 0.5e-9), Vec3(5e-7, 5e-7, 0.5e-9), 0.5e-9, false};
  EXPECT_DOUBLE_EQ(auto_exaggeration(m, {low}), make_display_frame(m).exaggeration);
}

}  // namespace
}  // namespace telenano::viewer
