// The height texture holds the pyramid, level by level, and a patch upload
// changes its rectangle of each level and nothing else.
#include "height_texture.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "draw_fixture.hpp"
#include "gl_context.hpp"

namespace telenano::viewer {
namespace {

std::vector<float> level_of(const HeightPyramid& p, int k) {
  return {p.data(k), p.data(k) + static_cast<std::size_t>(p.width(k)) * static_cast<std::size_t>(p.height(k))};
}

TEST(HeightTexture, HoldsEveryLevelOfThePyramid) {
  TELENANO_REQUIRE_GL();
  surface::HeightMap map = test::plane_map(37, 20);  // odd sizes: GL's floor(w / 2) levels
  HeightPyramid pyramid;
  pyramid.build(map, 1e-9);
  HeightTexture t;
  t.create(pyramid);
  EXPECT_NE(t.id(), 0u);
  ASSERT_GT(pyramid.levels(), 4);
  for (int k = 0; k < pyramid.levels(); ++k)
    EXPECT_EQ(t.download(k, pyramid.width(k), pyramid.height(k)), level_of(pyramid, k)) << "level " << k;
}

TEST(HeightTexture, AnUploadWritesItsRectanglesOnly) {
  TELENANO_REQUIRE_GL();
  surface::HeightMap map = test::plane_map(32, 32);
  HeightPyramid pyramid;
  pyramid.build(map, 0.0);
  HeightTexture t;
  t.create(pyramid);
  const std::vector<float> before = level_of(pyramid, 0);
  // A dent of 4 x 3 px at rows 10.. from the top, columns 5..
  for (std::size_t r = 10; r < 13; ++r)
    for (std::size_t c = 5; c < 9; ++c) map.set(r, c, -5e-9);
  LevelRects dirty{};
  ASSERT_TRUE(pyramid.update(map, {10, 5, 3, 4}, dirty));
  // Only level 0 uploaded: the texture has the new rectangle there and the old coarser levels.
  LevelRects level0{};
  level0[0] = dirty[0];
  t.upload(pyramid, level0);
  const std::vector<float> after = t.download(0, 32, 32);
  EXPECT_EQ(after, level_of(pyramid, 0));
  std::size_t changed = 0;
  for (std::size_t i = 0; i < after.size(); ++i) changed += after[i] != before[i] ? 1 : 0;
  EXPECT_EQ(changed, 12u);
  EXPECT_NE(t.download(1, 16, 16), level_of(pyramid, 1)) << "level 1 was not uploaded";
  t.upload(pyramid, dirty);
  for (int k = 0; k < pyramid.levels(); ++k)
    EXPECT_EQ(t.download(k, pyramid.width(k), pyramid.height(k)), level_of(pyramid, k)) << "level " << k;
}

}  // namespace
}  // namespace telenano::viewer
