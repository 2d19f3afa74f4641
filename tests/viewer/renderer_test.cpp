// The renderer's pictures, checked on their pixels (headless EGL).
#include "telenano/viewer/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl_context.hpp"
#include "telenano/core/error.hpp"
#include "telenano/viewer/offscreen_target.hpp"
#include "telenano/viewer/tip_glyphs.hpp"

namespace telenano::viewer {
namespace {

// A map of xres x yres with distinct, irregular heights over 0 .. 10 nm.
surface::HeightMap test_map(std::size_t xres, std::size_t yres) {
  surface::HeightMap m = surface::make_height_map(xres, yres, 1.5e-6, 1.5e-6 * static_cast<double>(yres) / static_cast<double>(xres));
  for (std::size_t r = 0; r < yres; ++r)
    for (std::size_t c = 0; c < xres; ++c)
      m.set(r, c, 1e-9 * std::fmod(3.7 * static_cast<double>(c) + 5.3 * static_cast<double>(r) + 0.9 * static_cast<double>(r * c), 10.0));
  return m;
}

struct Frame {
  OffscreenTarget target;
  Renderer renderer;
  explicit Frame(int w, int h, RendererOptions o = {}) : target(w, h, 0), renderer(o) {}
  RgbaImage draw(const Scene& s) {
    target.bind();
    renderer.render(s, target.width(), target.height());
    return target.read();
  }
};

int gray_of(const surface::HeightMap& m, double z) {
  const auto [lo, hi] = m.z_range();
  return static_cast<int>(std::lround(255.0 * (z - lo) / (hi - lo)));
}

bool is_red(Rgb8 c) { return c.r > 150 && c.g < 90 && c.b < 90; }
bool is_yellow(Rgb8 c) { return c.r > 140 && c.g > 100 && c.b < 70; }

// The tip 40 % of the relief above the highest point, the scene seen from the side.
Scene side_scene(const Renderer& r) {
  Scene s;
  s.palette = Palette::kGray;
  s.camera.yaw = 0.0;
  s.camera.pitch = 0.0;
  s.tip.p_ST = {0.75e-6, 0.5e-6, r.info().z_hi + 0.4 * (r.info().z_hi - r.info().z_lo)};
  return s;
}

TEST(Renderer, TheBallIsRedInContactAndNotOtherwise) {
  TELENANO_REQUIRE_GL();
  Frame f(320, 240);
  f.renderer.set_surface(test_map(64, 42));
  Scene s = side_scene(f.renderer);
  s.camera.pitch = 0.5;
  const ScreenPoint c = f.renderer.view(s, 320, 240).project(ball_centre_G(f.renderer.frame(), s.tip.p_ST));
  ASSERT_TRUE(c.in_front);
  for (bool contact : {true, false}) {
    s.tip.in_contact = contact;
    const Rgb8 px = f.draw(s).at(static_cast<int>(c.x), static_cast<int>(c.y));
    if (contact) {
      EXPECT_TRUE(is_red(px)) << int(px.r) << "," << int(px.g) << "," << int(px.b);
    } else {
      EXPECT_FALSE(is_red(px)) << int(px.r) << "," << int(px.g) << "," << int(px.b);
      EXPECT_GT(px.b, 150) << "the free ball is blue";
    }
  }
}

// Rows of yellow (cone) pixels: their first row and widths, top to bottom.
struct ConeShape {
  int top = -1;
  std::vector<int> widths;
};
ConeShape cone_rows(const RgbaImage& img) {
  ConeShape s;
  for (int y = 0; y < img.height; ++y) {
    int w = 0;
    for (int x = 0; x < img.width; ++x) w += is_yellow(img.at(x, y)) ? 1 : 0;
    if (w > 0) {
      if (s.top < 0) s.top = y;
      s.widths.push_back(w);
    }
  }
  return s;
}

TEST(Renderer, TheConePointsDownForAttractionAndUpForRepulsion) {
  TELENANO_REQUIRE_GL();
  Frame f(400, 300);
  f.renderer.set_surface(test_map(64, 42));
  Scene s = side_scene(f.renderer);
  const double ball_y = f.renderer.view(s, 400, 300).project(ball_centre_G(f.renderer.frame(), s.tip.p_ST)).y;
  for (double fz : {-120e-9, 120e-9}) {
    s.tip.f_T_S = {0.0, 0.0, fz};
    const ConeShape c = cone_rows(f.draw(s));
    ASSERT_GT(c.widths.size(), 20u) << "no cone drawn for Fz = " << fz;
    EXPECT_LT(c.top + static_cast<int>(c.widths.size()), ball_y) << "the cone sits above the ball";
    const std::size_t n = c.widths.size(), q = n / 4;
    double upper = 0.0, lower = 0.0;
    for (std::size_t i = 0; i < q; ++i) {
      upper += c.widths[i];
      lower += c.widths[n - 1 - i];
    }
    if (fz < 0.0) {
      EXPECT_GT(upper, 2.0 * lower) << "attraction: wide base on top, apex down";
    } else {
      EXPECT_GT(lower, 2.0 * upper) << "repulsion: wide base below, apex up";
    }
  }
  s.tip.f_T_S = {0.0, 0.0, 0.0};
  EXPECT_TRUE(cone_rows(f.draw(s)).widths.empty()) << "no force, no cone";
  // Twice the force, a longer cone.
  s.tip.f_T_S = {0.0, 0.0, 50e-9};
  const std::size_t small = cone_rows(f.draw(s)).widths.size();
  s.tip.f_T_S = {0.0, 0.0, 100e-9};
  EXPECT_GT(cone_rows(f.draw(s)).widths.size(), small + 5);
}

// Screen pixel of the centre of scan pixel (r, c) in a 2-D view.
std::pair<int, int> screen_of(const Renderer& r, const Scene& s, int w, int h, const surface::HeightMap& m,
                              std::size_t row, std::size_t col) {
  const ScreenPoint p = r.view(s, w, h).project(r.frame().to_G({m.x_of_col(col), m.y_of_row(row), 0.0}));
  return {static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
}

TEST(Renderer, TheTwoDViewIsTheGrayLevelImageOfTheData) {
  TELENANO_REQUIRE_GL();
  const int w = 600, h = 450;
  Frame f(w, h);
  const surface::HeightMap m = test_map(24, 16);
  f.renderer.set_surface(m);
  Scene s;
  s.view = ViewMode::kImage2d;
  s.palette = Palette::kGray;
  s.tip.show = false;
  const RgbaImage img = f.draw(s);
  for (std::size_t r = 0; r < m.yres; ++r) {
    for (std::size_t c = 0; c < m.xres; ++c) {
      const auto [x, y] = screen_of(f.renderer, s, w, h, m, r, c);
      const Rgb8 px = img.at(x, y);
      const int want = gray_of(m, m.at(r, c));
      EXPECT_NEAR(px.r, want, 1) << "scan pixel row " << r << ", column " << c;
      EXPECT_EQ(px.r, px.g);
      EXPECT_EQ(px.r, px.b);
    }
  }
  // The scan's top row is at the top of the image: frame S has y up.
  EXPECT_LT(screen_of(f.renderer, s, w, h, m, 0, 0).second, screen_of(f.renderer, s, w, h, m, 15, 0).second);
}

TEST(Renderer, APatchUploadChangesOnlyThePatch) {
  TELENANO_REQUIRE_GL();
  const int w = 600, h = 450;
  Frame f(w, h);
  surface::HeightMap m = test_map(24, 16);
  f.renderer.set_surface(m);
  Scene s;
  s.view = ViewMode::kImage2d;
  s.palette = Palette::kGray;
  s.tip.show = false;
  const RgbaImage before = f.draw(s);
  const std::vector<float> level0_before = f.renderer.download_level(0);

  const deformation::PixelRect rect{5, 9, 4, 6};  // rows 5..8 from the top, columns 9..14
  const double z_patch = m.z_range().first + 0.25 * (m.z_range().second - m.z_range().first);
  for (std::size_t r = rect.row0; r < rect.row0 + rect.rows; ++r)
    for (std::size_t c = rect.col0; c < rect.col0 + rect.cols; ++c) m.set(r, c, z_patch);
  ASSERT_TRUE(f.renderer.update_patch(m, rect));
  const RgbaImage after = f.draw(s);

  // On the GPU: the patch's texels changed to the new heights, nothing else.
  const std::vector<float> level0 = f.renderer.download_level(0);
  for (int j = 0; j < 16; ++j) {
    for (int i = 0; i < 24; ++i) {
      const std::size_t r = 15 - static_cast<std::size_t>(j), c = static_cast<std::size_t>(i);
      const bool inside = r >= 5 && r < 9 && c >= 9 && c < 15;
      const std::size_t at = static_cast<std::size_t>(j * 24 + i);
      if (inside) {
        EXPECT_FLOAT_EQ(level0[at], static_cast<float>(z_patch - f.renderer.frame().z_ref));
      } else {
        EXPECT_EQ(level0[at], level0_before[at]) << "texel " << i << "," << j;
      }
    }
  }
  for (int k = 1; k < f.renderer.pyramid().levels(); ++k) {
    const std::vector<float> gpu = f.renderer.download_level(k);
    for (std::size_t i = 0; i < gpu.size(); ++i) ASSERT_EQ(gpu[i], f.renderer.pyramid().data(k)[i]) << "level " << k;
  }

  // On screen: the pixels over the patch show its gray, all others are unchanged.
  const auto [x0, y0] = screen_of(f.renderer, s, w, h, m, 5, 9);   // centre of the patch's top-left pixel
  const auto [x1, y1] = screen_of(f.renderer, s, w, h, m, 8, 14);  // and of its bottom-right pixel
  const double half = 0.5 * (x1 - x0) / 5.0;                      // half a scan pixel on screen [px]
  const int want = gray_of(m, z_patch);
  int changed_inside = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool in = x > x0 - half + 1 && x < x1 + half - 1 && y > y0 - half + 1 && y < y1 + half - 1;
      const bool out = x < x0 - half - 1 || x > x1 + half + 1 || y < y0 - half - 1 || y > y1 + half + 1;
      if (in) {
        EXPECT_NEAR(after.at(x, y).r, want, 1) << x << "," << y;
        changed_inside += after.at(x, y) == before.at(x, y) ? 0 : 1;
      } else if (out) {
        ASSERT_EQ(after.at(x, y), before.at(x, y)) << "pixel " << x << "," << y << " outside the patch changed";
      }
    }
  }
  EXPECT_GT(changed_inside, 100);
}

TEST(Renderer, AThreeDPatchUploadChangesOnlyThePatchsNeighbourhood) {
  TELENANO_REQUIRE_GL();
  const int w = 400, h = 300;
  // At true scale (exaggeration 1) the 10 nm relief on 1.5 um is flat: no
  // steep face is seen edge-on, where a fragment would read a coarse mip
  // level whose texels reach across the patch.
  Frame f(w, h, RendererOptions{SurfaceMesh::kLodGrid, kDefaultMaxCells, 1.0});
  surface::HeightMap m = test_map(48, 32);  // one vertex per scan pixel, mip level 0
  f.renderer.set_surface(m);
  Scene s;
  s.palette = Palette::kGray;
  s.tip.show = false;
  // From high above, magnified: every fragment reads mip level 0, so only
  // the patch's own texels (and the normals one pixel around) matter.
  s.camera.pitch = 1.45;
  const RgbaImage before = f.draw(s);
  const deformation::PixelRect rect{12, 20, 5, 5};
  for (std::size_t r = rect.row0; r < rect.row0 + rect.rows; ++r)
    for (std::size_t c = rect.col0; c < rect.col0 + rect.cols; ++c) m.set(r, c, m.at(r, c) - 4e-9);
  ASSERT_TRUE(f.renderer.update_patch(m, rect));
  const RgbaImage after = f.draw(s);
  // Screen box of the patch grown by two scan pixels (normals reach one
  // pixel out), over the full height range.
  const ViewTransform v = f.renderer.view(s, w, h);
  double bx0 = 1e9, by0 = 1e9, bx1 = -1e9, by1 = -1e9;
  for (double x : {m.x_of_col(rect.col0 - 2), m.x_of_col(rect.col0 + rect.cols + 1)})
    for (double y : {m.y_of_row(rect.row0 - 2), m.y_of_row(rect.row0 + rect.rows + 1)})
      for (double z : {m.z_range().first - 5e-9, m.z_range().second}) {
        const ScreenPoint p = v.project(f.renderer.frame().to_G({x, y, z}));
        bx0 = std::min(bx0, p.x);
        bx1 = std::max(bx1, p.x);
        by0 = std::min(by0, p.y);
        by1 = std::max(by1, p.y);
      }
  int changed = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (after.at(x, y) == before.at(x, y)) continue;
      ++changed;
      ASSERT_TRUE(x >= bx0 - 1 && x <= bx1 + 1 && y >= by0 - 1 && y <= by1 + 1) << "pixel " << x << "," << y;
    }
  }
  EXPECT_GT(changed, 20);
}

TEST(Renderer, BadSurfacesAreRejectedAndMismatchedPatchesIgnored) {
  TELENANO_REQUIRE_GL();
  Renderer r;
  EXPECT_FALSE(r.has_surface());
  surface::HeightMap flat = surface::make_height_map(16, 16, 1e-6, 1e-6);
  try {
    r.set_surface(flat);
    FAIL() << "a constant map was accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("constant"), std::string::npos) << e.what();
  }
  surface::HeightMap holes = test_map(16, 16);
  holes.set(3, 4, std::nan(""));
  EXPECT_THROW(r.set_surface(holes), InvalidParameter);
  EXPECT_FALSE(r.has_surface());
  r.set_surface(test_map(16, 16));
  EXPECT_FALSE(r.update_patch(test_map(8, 8), {0, 0, 2, 2}));
  EXPECT_FALSE(r.update_patch(test_map(16, 16), {}));
  EXPECT_THROW(Renderer(RendererOptions{SurfaceMesh::kLodGrid, 0, 0.0}), InvalidParameter);
}

TEST(Renderer, TheFullMeshBaselineDrawsTheSameSurface) {
  TELENANO_REQUIRE_GL();
  const int w = 320, h = 240;
  Frame grid(w, h), full(w, h, RendererOptions{SurfaceMesh::kFullMesh, kDefaultMaxCells, 0.0});
  const surface::HeightMap m = test_map(40, 30);
  grid.renderer.set_surface(m);
  full.renderer.set_surface(m);
  Scene s;
  s.palette = Palette::kGray;
  s.tip.show = false;
  const RgbaImage a = grid.draw(s), b = full.draw(s);
  // Both cover the same screen area (background elsewhere).
  int both = 0, one = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool ga = !(a.at(x, y) == s.background), gb = !(b.at(x, y) == s.background);
      both += ga && gb;
      one += ga != gb;
    }
  }
  EXPECT_GT(both, 8000);
  EXPECT_LT(one, both / 50);
  EXPECT_EQ(full.renderer.last_frame().triangles, 2u * 39u * 29u);
}

}  // namespace
}  // namespace telenano::viewer
