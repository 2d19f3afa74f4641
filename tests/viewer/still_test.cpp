#include "telenano/viewer/still.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gl_context.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::viewer {
namespace {

TEST(Still, RendersTheSceneAtTheAskedSize) {
  TELENANO_REQUIRE_GL();
  surface::TipsParams tp;
  tp.xres = tp.yres = 64;
  const surface::HeightMap m = surface::make_tips(tp);
  Scene s;
  s.tip.p_ST = {4.5e-6, 4.5e-6, 0.8e-6};
  s.tip.in_contact = true;
  StillOptions o;
  o.width = 320;
  o.height = 200;
  const RgbaImage img = render_still(m, s, o);
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 200);
  int red = 0, background = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb8 c = img.at(x, y);
      red += c.r > 150 && c.g < 90 && c.b < 90 ? 1 : 0;
      background += c == s.background ? 1 : 0;
    }
  EXPECT_GT(red, 10) << "the ball in contact";
  EXPECT_GT(background, 1000);
  EXPECT_LT(background, 320 * 200);
}

TEST(Still, ObjectsAreDrawnWhereTheyLieInBothViews) {
  TELENANO_REQUIRE_GL();
  // A gray 2-D image (or gold 3-D surface) of a rough scan and one large
  // highlighted sphere in its left half: orange pixels there, none in the
  // right half.
  surface::RoughParams rp;
  rp.xres = rp.yres = 64;
  rp.xreal = rp.yreal = 1e-6;
  const surface::HeightMap m = surface::make_rough(rp);
  for (ViewMode view : {ViewMode::kImage2d, ViewMode::kSurface3d}) {
    Scene s;
    s.view = view;
    s.palette = Palette::kGray;
    s.tip.show = false;
    s.objects.push_back({Vec3(0.25e-6, 0.5e-6, 60e-9), Vec3(0.25e-6, 0.5e-6, 60e-9), 60e-9, true});
    StillOptions o;
    o.width = o.height = 256;
    o.overlay = false;
    const RgbaImage img = render_still(m, s, o);
    int left = 0, right = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const Rgb8 c = img.at(x, y);
        const bool orange = c.r > c.b + 100 && c.g > c.b + 30;
        (x < img.width / 2 ? left : right) += orange ? 1 : 0;
      }
    EXPECT_GT(left, 50) << "the sphere, view " << static_cast<int>(view);
    EXPECT_EQ(right, 0) << "view " << static_cast<int>(view);
  }
}

TEST(Still, AnObjectsPathIsDrawnOverTheView) {
  TELENANO_REQUIRE_GL();
  // A gray 2-D image with the overlay, and a path across its lower half only
  // (y = 0.25 um, x from 0.2 to 0.8 um): orange pixels below the middle, none above.
  surface::RoughParams rp;
  rp.xres = rp.yres = 64;
  rp.xreal = rp.yreal = 1e-6;
  const surface::HeightMap m = surface::make_rough(rp);
  Scene s;
  s.view = ViewMode::kImage2d;
  s.palette = Palette::kGray;
  s.tip.show = false;
  s.show_colour_bar = false;
  s.object_paths = {{Vec3(0.2e-6, 0.25e-6, 0.0), Vec3(0.5e-6, 0.25e-6, 0.0), Vec3(0.8e-6, 0.25e-6, 0.0)}};
  StillOptions o;
  o.width = o.height = 256;
  const RgbaImage img = render_still(m, s, o);
  int below = 0, above = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb8 c = img.at(x, y);
      (y > img.height / 2 ? below : above) += c.r > c.b + 100 && c.g > c.b + 30 ? 1 : 0;
    }
  EXPECT_GT(below, 60) << "the path's line";
  EXPECT_EQ(above, 0);
}

TEST(Still, BadInputFailsBeforeAnyDrawing) {
  // These fail without a GL context too: the checks come first.
  surface::HeightMap flat = surface::make_height_map(8, 8, 1e-6, 1e-6);
  try {
    render_still(flat, Scene{});
    FAIL() << "a constant map was rendered";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("constant"), std::string::npos) << e.what();
  }
  surface::HeightMap ok = surface::make_height_map(8, 8, 1e-6, 1e-6);
  ok.set(0, 0, 1e-9);
  StillOptions o;
  o.width = 4;
  EXPECT_THROW(render_still(ok, Scene{}, o), InvalidParameter);
  surface::HeightMap holes = ok;
  holes.set(1, 1, std::nan(""));
  EXPECT_THROW(render_still(holes, Scene{}), InvalidParameter);
}

}  // namespace
}  // namespace telenano::viewer
