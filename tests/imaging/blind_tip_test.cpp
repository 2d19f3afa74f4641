// Blind tip estimation: a characterizer of spikes much sharper than the tip,
// imaged by a known tip, gives that tip back: never below it, its apex radius
// within 25 %, with noise too; a flat gives the largest tip; bad arguments
// are refused by name.
#include "telenano/imaging/blind_tip.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "samples.hpp"
#include "telenano/core/error.hpp"
#include "telenano/imaging/dilation.hpp"
#include "telenano/imaging/tip_shape.hpp"
#if TELENANO_HAVE_GWYDDION_TIP
#include "gwyddion_tip.hpp"
#endif

namespace telenano::imaging {
namespace {

constexpr double kPx = 2e-9;        // pixel [m]
constexpr std::size_t kTipPx = 21;  // the tip map's width [px]: 40 nm across
constexpr std::size_t kImagePx = 256;

// An 8 x 8 array of 5 deg cones 55..65 nm high at a 64 nm pitch, their apexes
// off the pixel centres by up to half a pixel: far sharper than a 20 deg tip,
// and far enough apart that the 40 nm tip map meets one at a time.
surface::HeightMap spikes() {
  surface::HeightMap s = surface::make_height_map(kImagePx, kImagePx, kImagePx * kPx, kImagePx * kPx);
  std::mt19937_64 rng(11);
  const auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const double cot = 1.0 / std::tan(5.0 * std::numbers::pi / 180.0);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const double xc = (32.0 + 64.0 * i + uniform() - 0.5) * 1e-9, yc = (32.0 + 64.0 * j + uniform() - 0.5) * 1e-9;
      const double height = 55e-9 + 10e-9 * uniform();
      for (std::size_t r = 0; r < s.yres; ++r)
        for (std::size_t c = 0; c < s.xres; ++c) {
          const double v = height - cot * std::hypot(s.x_of_col(c) - xc, s.y_of_row(r) - yc);
          if (v > s.at(r, c)) s.set(r, c, v);
        }
    }
  return s;
}

// The tip that makes the image, cut to kTipPx pixels like the estimate.
surface::HeightMap true_tip(double radius) { return make_tip({radius, 20.0}, kPx, kPx, 1e-6, kTipPx); }

// White noise of rms `sigma` [m] (Box-Muller over mt19937_64, whose output the standard fixes).
void add_noise(surface::HeightMap& m, double sigma) {
  std::mt19937_64 rng(5);
  const auto uniform = [&rng] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
  for (auto& v : m.data)
    v = static_cast<surface::Sample>(v + sigma * std::sqrt(-2.0 * std::log(uniform())) *
                                             std::cos(2.0 * std::numbers::pi * uniform()));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(BlindTip, SharpSpikesGiveTheTipBackAnUpperBoundWithItsApexRadius) {
  for (const double radius : {10e-9, 20e-9}) {
    const surface::HeightMap tip = true_tip(radius);
    ASSERT_EQ(tip.xres, kTipPx);
    const surface::HeightMap image = dilate(spikes(), tip, "spikes");
    const auto t0 = std::chrono::steady_clock::now();
    const BlindTip est = estimate_tip(image, {kTipPx, 0.0, 50}, "spikes");
    const double took = seconds_since(t0);
    EXPECT_TRUE(est.converged);
    ASSERT_EQ(est.tip.xres, kTipPx);
    ASSERT_EQ(est.tip.yres, kTipPx);
    EXPECT_EQ(est.tip.at(kTipPx / 2, kTipPx / 2), 0.0f);
    // Villarrubia's bound: never below the true tip, to the float rounding
    // of the 65 nm heights (a few 1e-15 m); and close to it near the apex.
    const double ulp = 8.0 * std::numeric_limits<float>::epsilon() * 65e-9;
    double worst = 0.0;
    for (std::size_t i = 0; i < tip.data.size(); ++i) {
      ASSERT_GE(est.tip.data[i], tip.data[i] - ulp) << i;
      ASSERT_LE(est.tip.data[i], 0.0f) << i;
      worst = std::max(worst, static_cast<double>(est.tip.data[i] - tip.data[i]));
    }
    const TipApex fit = fit_tip_apex(est.tip, "estimate");
    const TipApex exact = fit_tip_apex(tip, "true tip");
    EXPECT_NEAR(fit.apex_radius, radius, 0.25 * radius);
    EXPECT_NEAR(fit.half_angle_deg, 20.0, 5.0);
    std::printf(
        "R %.3g nm: estimated %.3g nm (%zu px), fit to the true tip %.3g nm; half angle %.3g deg (%zu px); "
        "largest excess %.3g nm; %zu passes, %zu refinements, %.2f s\n",
        radius * 1e9, fit.apex_radius * 1e9, fit.fit_px, exact.apex_radius * 1e9, fit.half_angle_deg, fit.flank_px,
        worst * 1e9, est.iterations, est.refinements, took);
  }
}

TEST(BlindTip, WithNoiseAndTheThresholdTheApexRadiusHolds) {
  // A threshold of 4 x the estimated noise: at 3 x the noise's extremes on the
  // floor carve the tip too sharp; higher, it blunts the apex of the 20 nm
  // tip (docs/imaging.md).
  struct Case {
    double radius, sigma;
  };
  for (const Case k : {Case{10e-9, 0.05e-9}, Case{10e-9, 0.1e-9}, Case{20e-9, 0.05e-9}}) {
    surface::HeightMap image = dilate(spikes(), true_tip(k.radius), "spikes");
    add_noise(image, k.sigma);
    const double noise = image_noise(image, "noisy");
    EXPECT_GT(noise, 0.8 * k.sigma);  // the median ignores the spikes, the tip's curvature
    EXPECT_LT(noise, 1.4 * k.sigma);
    const auto t0 = std::chrono::steady_clock::now();
    const BlindTip est = estimate_tip(image, {kTipPx, 4.0 * noise, 50}, "noisy");
    const double took = seconds_since(t0);
    EXPECT_TRUE(est.converged);
    const TipApex fit = fit_tip_apex(est.tip, "estimate");
    EXPECT_NEAR(fit.apex_radius, k.radius, 0.25 * k.radius);
    std::printf(
        "R %.3g nm, noise %.3g nm (estimated %.3g nm), threshold %.3g nm: estimated R %.3g nm, half angle "
        "%.3g deg; %zu passes, %.2f s\n",
        k.radius * 1e9, k.sigma * 1e9, noise * 1e9, 4e9 * noise, fit.apex_radius * 1e9, fit.half_angle_deg,
        est.iterations, took);
  }
}

TEST(BlindTip, AFlatGivesTheLargestTip) {
  const surface::HeightMap flat = surface::make_height_map(64, 64, 128e-9, 128e-9);
  const BlindTip est = estimate_tip(flat, {15, 0.0, 50}, "flat");
  EXPECT_TRUE(est.converged);
  EXPECT_EQ(est.refinements, 0u);
  for (const auto v : est.tip.data) ASSERT_EQ(v, 0.0f);
  const TipApex fit = fit_tip_apex(est.tip, "flat tip");
  EXPECT_TRUE(std::isinf(fit.apex_radius));
  EXPECT_TRUE(std::isnan(fit.half_angle_deg));
}

TEST(BlindTip, BadArgumentsAreRefusedByName) {
  const surface::HeightMap img = surface::make_height_map(32, 32, 64e-9, 64e-9);
  const auto names = [&](const BlindTipParameters& p, const std::string& name) {
    try {
      (void)estimate_tip(img, p, "img");
    } catch (const InvalidParameter& e) {
      EXPECT_EQ(e.parameter(), name) << e.what();
      return;
    }
    ADD_FAILURE() << name << " accepted";
  };
  names({20, 0.0, 50}, "blind_tip.tip_px");  // even
  names({1, 0.0, 50}, "blind_tip.tip_px");   // too small
  names({33, 0.0, 50}, "blind_tip.tip_px");  // wider than the image
  names({15, -1e-9, 50}, "blind_tip.threshold");
  names({15, std::numeric_limits<double>::quiet_NaN(), 50}, "blind_tip.threshold");
  names({15, 0.0, 0}, "blind_tip.max_iterations");
  surface::HeightMap holed = img;
  holed.data[5] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW((void)estimate_tip(holed, {15, 0.0, 50}, "holed"), InvalidParameter);
  EXPECT_THROW((void)fit_tip_apex(surface::make_height_map(4, 5, 8e-9, 10e-9), "even"), InvalidParameter);
}

// Gwyddion's blind estimation (gwy_tip_estimate_full) is the same
// algorithm, on heights it quantises to 1/10000 of the image's range. On one
// spike of the characterizer, imaged by the 10 nm tip, the two estimates
// agree to a few of those steps and their apex radii to 1 %. On the whole
// 8 x 8 array Gwyddion 2.62's, called so, falls below the tip that made the
// image (docs/imaging.md, "The tip's shape"); ours stays an upper bound.
TEST(BlindTip, AgreesWithGwyddionWhereItsLibraryIsInstalled) {
#if TELENANO_HAVE_GWYDDION_TIP
  surface::HeightMap one = surface::make_height_map(128, 128, 128 * kPx, 128 * kPx);
  const double cot = 1.0 / std::tan(5.0 * std::numbers::pi / 180.0);
  for (std::size_t r = 0; r < one.yres; ++r)
    for (std::size_t c = 0; c < one.xres; ++c)
      one.set(r, c, std::max(0.0, 60e-9 - cot * std::hypot(one.x_of_col(c) - 128.3e-9, one.y_of_row(r) - 127.8e-9)));
  const surface::HeightMap truth = true_tip(10e-9);
  struct Compared {
    double differ = 0.0, below_ours = 0.0, below_theirs = 0.0, r_ours = 0.0, r_theirs = 0.0, step = 0.0;
  };
  const auto compare = [&](const surface::HeightMap& surface) {
    const surface::HeightMap image = dilate(surface, truth, "image");
    const BlindTip ours = estimate_tip(image, {kTipPx, 0.0, 50}, "image");
    const test::GwyddionTip theirs = test::gwyddion_estimate_tip(image, kTipPx, 0.0);
    EXPECT_GT(theirs.refinements, 0);
    Compared k;
    const auto [lo, hi] = image.z_range();
    k.step = (hi - lo) / 10000.0;  // Gwyddion's height step [m]
    for (std::size_t i = 0; i < ours.tip.data.size(); ++i) {
      const double t = truth.data[i], a = ours.tip.data[i], b = theirs.tip.data[i];
      k.differ = std::max(k.differ, std::abs(a - b));
      k.below_ours = std::max(k.below_ours, t - a);
      k.below_theirs = std::max(k.below_theirs, t - b);
    }
    k.r_ours = fit_tip_apex(ours.tip, "ours").apex_radius;
    k.r_theirs = fit_tip_apex(theirs.tip, "Gwyddion's").apex_radius;
    std::printf(
        "%zu px: the tips differ by %.3f nm at most (%.1f of Gwyddion's steps); below the true tip by %.3f nm, "
        "Gwyddion's by %.3f nm; apex %.2f nm, Gwyddion's %.2f nm\n",
        image.xres, 1e9 * k.differ, k.differ / k.step, 1e9 * k.below_ours, 1e9 * k.below_theirs, 1e9 * k.r_ours,
        1e9 * k.r_theirs);
    return k;
  };
  const Compared single = compare(one);
  EXPECT_LE(single.differ, 5.0 * single.step);
  EXPECT_NEAR(single.r_ours, single.r_theirs, 0.01 * single.r_theirs);
  EXPECT_LE(single.below_theirs, 5.0 * single.step);
  const Compared array = compare(spikes());
  EXPECT_LE(array.below_ours, 1e-13) << "ours is an upper bound (to float rounding)";
  EXPECT_NEAR(array.r_ours, 10e-9, 0.25 * 10e-9);
#else
  const std::string why =
      "no comparison: Gwyddion's library headers (libgwyddion20-dev, libglib2.0-dev) were not found when the tests "
      "were configured; scripts/install-deps.sh --tests installs them";
  if (test::running_in_ci()) FAIL() << why;
  GTEST_SKIP() << why;
#endif
}

}  // namespace
}  // namespace telenano::imaging
