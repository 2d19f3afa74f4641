#include "telenano/experiment/deform_sequence.hpp"

#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/viewer/headless_context.hpp"
#include "telenano/viewer/image.hpp"
#include "temp_path.hpp"

namespace telenano::experiment {
namespace {

bool is_red(viewer::Rgb8 c) { return c.r > 140 && c.r > c.g + 60 && c.r > c.b + 60 && c.g < 130; }
bool is_blue(viewer::Rgb8 c) { return c.b > 150 && c.r < 120; }

// Pixels of `pred` within `radius` px of (x, y).
template <class P>
int count_near(const viewer::RgbaImage& im, double x, double y, int radius, P pred) {
  int n = 0;
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int px = static_cast<int>(x) + dx, py = static_cast<int>(y) + dy;
      if (px >= 0 && py >= 0 && px < im.width && py < im.height && pred(im.at(px, py))) ++n;
    }
  return n;
}

int differing_pixels(const viewer::RgbaImage& a, const viewer::RgbaImage& b) {
  int n = 0;
  for (std::size_t i = 0; i + 3 < a.pixels.size(); i += 4)
    if (a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2]) ++n;
  return n;
}

}  // namespace

TEST(DeformSequence, FourFramesDifferAsFig10Describes) {
  try {
    viewer::HeadlessContext probe;
  } catch (const Error& e) {
    if (std::getenv("CI") != nullptr) FAIL() << "no headless GL context under CI: " << e.what();
    GTEST_SKIP() << "no headless GL context: " << e.what();
  }
  ExperimentConfig c = paper_config();
  c.render.width = 480;
  c.render.height = 360;
  c.stack.profile.approach_time = 1.0;
  const auto dir = test::temp_path("ds");
  const DeformSequenceResult r = run_deform_sequence(c, {}, dir);
  const auto& f = r.frames;
  // far: no force, no contact; close: attraction; contact: repulsion and a
  // dent; harder: more force and a deeper dent.
  EXPECT_LT(std::abs(f[0].f_T_S.z()), 0.1e-9);
  EXPECT_FALSE(f[0].in_contact);
  EXPECT_LT(f[1].f_T_S.z(), -0.3e-9);
  EXPECT_FALSE(f[1].in_contact);
  EXPECT_TRUE(f[1].cone_points_down);
  EXPECT_TRUE(f[2].in_contact);
  EXPECT_GT(f[2].f_T_S.z(), 0.0);
  EXPECT_FALSE(f[2].cone_points_down);
  EXPECT_GT(f[2].dent, 0.2e-9);
  EXPECT_GT(f[3].f_T_S.z(), 5.0 * f[2].f_T_S.z());
  EXPECT_GT(f[3].dent, 1.5 * f[2].dent);
  EXPECT_EQ(f[0].dent, 0.0);
  EXPECT_EQ(f[1].dent, 0.0);

  // Pixels: the ball is blue while free and red at contact (pushing harder
  // sinks it into its dent, drawn faintly there); the readout's status line
  // (top left) is red in contact; every frame differs from the others.
  std::array<viewer::RgbaImage, 4> im;
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(std::filesystem::exists(f[k].png));
    im[k] = f[k].image;
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(count_near(im[k], f[k].ball_x, f[k].ball_y, 6, is_blue), 10) << f[k].name;
    EXPECT_EQ(count_near(im[k], f[k].ball_x, f[k].ball_y, 6, is_red), 0) << f[k].name;
  }
  EXPECT_GT(count_near(im[2], f[2].ball_x, f[2].ball_y, 8, is_red), 10);
  EXPECT_EQ(count_near(im[2], f[2].ball_x, f[2].ball_y, 8, is_blue), 0);
  for (int k = 0; k < 4; ++k) {
    const int red_text = count_near(im[k], 100, 30, 30, is_red);
    if (f[k].in_contact) {
      EXPECT_GT(red_text, 20) << f[k].name;
    } else {
      EXPECT_EQ(red_text, 0) << f[k].name;
    }
  }
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) EXPECT_GT(differing_pixels(im[a], im[b]), 500) << a << " vs " << b;
  EXPECT_TRUE(std::filesystem::exists(r.contact_sheet));
  std::filesystem::remove_all(dir);
}

}  // namespace telenano::experiment
