#include "telenano/surface/synthetic.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::surface {
namespace {

TEST(Synthetic, TipsAre700nmHighOnAFlatSubstrate) {
  const HeightMap m = make_tips({.xres = 301, .yres = 301, .xreal = 3e-6, .yreal = 3e-6});
  const auto [lo, hi] = m.z_range();
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 700e-9, 1e-12);  // pixel 150 sits on the apex
}

TEST(Synthetic, ParticlesAreSpheresOnTheSubstrate) {
  const HeightMap m = make_particles({});
  const auto [lo, hi] = m.z_range();
  EXPECT_EQ(lo, 0.0);
  EXPECT_LE(hi, 40e-9);
  EXPECT_GT(hi, 35e-9);
}

TEST(Synthetic, StepsRiseByTheStepHeight) {
  const HeightMap m = make_steps({.xres = 200, .yres = 4});
  // 1 um / 100 nm terraces: 10 steps across.
  const auto [lo, hi] = m.z_range();
  EXPECT_NEAR((hi - lo) / 0.314e-9, 10.0, 0.6);
}

TEST(Synthetic, RoughHasTheRmsAndIsSeeded) {
  const HeightMap a = make_rough({.seed = 3});
  double s2 = 0.0, mean = 0.0;
  for (double v : a.data) {
    s2 += v * v;
    mean += v;
  }
  EXPECT_NEAR(std::sqrt(s2 / static_cast<double>(a.data.size())), 1e-9, 1e-15);
  // Zero mean in double; rounding each sample to float (< 6e-17 m for |z| < 2 nm)
  // leaves a mean far below 1e-18 m.
  EXPECT_NEAR(mean / static_cast<double>(a.data.size()), 0.0, 1e-18);
  const HeightMap b = make_rough({.seed = 3}), c = make_rough({.seed = 4});
  EXPECT_TRUE(std::equal(a.data.begin(), a.data.end(), b.data.begin()));
  EXPECT_FALSE(std::equal(a.data.begin(), a.data.end(), c.data.begin()));
}

TEST(Synthetic, ByNameWithParameters) {
  const HeightMap m = make_synthetic("tips", {{"xres", "32"}, {"height", "1e-7"}});
  EXPECT_EQ(m.xres, 32u);
  EXPECT_THROW(make_synthetic("tips", {{"hieght", "1"}}), InvalidParameter);
  EXPECT_THROW(make_synthetic("tips", {{"xres", "-3"}}), InvalidParameter);
  EXPECT_THROW(make_synthetic("tips", {{"height", "-1"}}), InvalidParameter);
  EXPECT_THROW(make_synthetic("volcano"), InvalidParameter);
  EXPECT_NO_THROW(make_synthetic("particles", {{"seed", "9"}}));
}

}  // namespace
}  // namespace telenano::surface
