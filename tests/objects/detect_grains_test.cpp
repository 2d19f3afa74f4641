// The grains: threshold and watershed (detect_grains.cpp).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "detect_fixtures.hpp"
#include "detect_steps.hpp"

namespace telenano::objects {
namespace {

using namespace testing;

TEST(DetectGrains, SeparatesTwoTouchingSpheres) {
  // Touching on the substrate: centres 2r apart; their images merge into one grain above the threshold.
  const std::vector<TrueParticle> ps = {{500e-9, 500e-9, 10e-9}, {520e-9, 500e-9, 10e-9}};
  const Detection d = detect_particles(scan_of(ps).map, {}, "scan");
  ASSERT_EQ(d.particles.size(), 2u);
  for (const TrueParticle& t : ps) {
    const DetectedParticle* p = nearest(d, t.x, t.y);
    ASSERT_NE(p, nullptr);
    EXPECT_NEAR(p->x, t.x, 0.25 * kPx);
    EXPECT_NEAR(p->y, t.y, 0.25 * kPx);
    EXPECT_NEAR(p->radius, t.radius, 0.05 * t.radius);
  }
}

// Two Gaussian bumps 1 nm high whose sum dips by `dip` between them, no noise.
surface::HeightMap two_bumps_grains(double separation_px) {
  surface::HeightMap m = surface::make_height_map(64, 32, 64 * kPx, 32 * kPx);
  for (std::size_t r = 0; r < m.yres; ++r)
    for (std::size_t c = 0; c < m.xres; ++c) {
      const double v = static_cast<double>(r) - 16.0, u0 = static_cast<double>(c) - 32.0 + 0.5 * separation_px,
                   u1 = static_cast<double>(c) - 32.0 - 0.5 * separation_px;
      m.set(r, c, 1e-9 * (std::exp(-(u0 * u0 + v * v) / 18.0) + std::exp(-(u1 * u1 + v * v) / 18.0)));
    }
  return m;
}

TEST(DetectGrains, NeighboursSplitOnlyWhenTheDipIsDeeperThanTheDynamic) {
  const surface::HeightMap m = two_bumps_grains(12.0);
  // On the binomial mean the peaks stand about 0.65 nm above the saddle.
  const detail::Grains deep = detail::find_grains(m, 0.05e-9, 0.3e-9);
  ASSERT_EQ(deep.grains.size(), 2u);
  EXPECT_EQ(deep.grains[0].pixels + deep.grains[1].pixels, deep.mask.size());
  // The bumps are symmetric about column 32, the watershed line: each grain has one side.
  for (const detail::Grain& g : deep.grains) EXPECT_TRUE(g.col1 <= 32 || g.col0 >= 32) << g.col0 << ".." << g.col1;
  EXPECT_EQ(detail::find_grains(m, 0.05e-9, 0.9e-9).grains.size(), 1u);
}

TEST(DetectGrains, GrainsBelowFourPixelsAreNoise) {
  surface::HeightMap m = surface::make_height_map(16, 16, 16 * kPx, 16 * kPx);
  m.set(3, 3, 1e-9);
  m.set(3, 4, 1e-9);
  m.set(4, 3, 1e-9);  // 3 pixels
  for (std::size_t r = 10; r < 12; ++r)
    for (std::size_t c = 10; c < 12; ++c) m.set(r, c, 1e-9);  // 4 pixels
  const detail::Grains g = detail::find_grains(m, 0.5e-9, 0.1e-9);
  ASSERT_EQ(g.grains.size(), 1u);
  EXPECT_EQ(g.grains[0].pixels, kMinGrainPixels);
  EXPECT_EQ(g.label_at(3, 3, m.xres), -1);
  EXPECT_EQ(g.label_at(10, 11, m.xres), 0);
  EXPECT_EQ(g.label_at(0, 0, m.xres), -1);
}

}  // namespace
}  // namespace telenano::objects
