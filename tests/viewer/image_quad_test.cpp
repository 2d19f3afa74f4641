// The 2-D view's quad: over the whole scan, each pixel one flat gray from the
// palette.
#include "image_quad.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "draw_fixture.hpp"
#include "gl_context.hpp"

namespace telenano::viewer {
namespace {

TEST(ImageQuad, CoversTheScanWithEachPixelsPaletteColour) {
  TELENANO_REQUIRE_GL();
  // 4 x 4 px magnified 16 times: scan pixel (c, r) covers target pixels 16c .. 16c + 15.
  const surface::HeightMap map = test::plane_map(4, 4);
  test::DrawFixture f(map, 64);
  ImageQuad quad;
  f.clear();
  quad.draw(f.ctx, 0.0f);
  const RgbaImage img = f.target.read();
  const auto [lo, hi] = map.z_range();
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::size_t c = 0; c < 4; ++c) {
      const int gray = static_cast<int>(std::lround(255.0 * (map.at(r, c) - lo) / (hi - lo)));
      // The rows of the image are the map's, top first; nearest magnification: flat up to the pixel's edges.
      for (int dx : {1, 14})
        for (int dy : {1, 14}) {
          const Rgb8 px = img.at(16 * static_cast<int>(c) + dx, 16 * static_cast<int>(r) + dy);
          EXPECT_NEAR(px.r, gray, 1) << r << "," << c;
          EXPECT_EQ(px.r, px.g);
          EXPECT_EQ(px.g, px.b);
        }
    }
  }
}

}  // namespace
}  // namespace telenano::viewer
