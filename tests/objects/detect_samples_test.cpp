// detect_particles on the real scans of ../shared/afm-samples (tests/support/samples.hpp).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "samples.hpp"
#include "telenano/objects/detect.hpp"
#include "telenano/surface/load_surface.hpp"

namespace telenano::objects {
namespace {

Detection detect_file(const std::filesystem::path& file, int channel, double min_height) {
  const surface::SurfaceFile f = surface::load_surface(file.string());
  DetectOptions o;
  o.min_height = min_height;
  return detect_particles(f.channel(channel), o, file.string());
}

void expect_plausible(const Detection& d, const std::string& what) {
  const auto [zmin, zmax] = d.levelled.z_range();
  for (const DetectedParticle& p : d.particles) {
    EXPECT_GE(p.x, 0.0) << what;
    EXPECT_LE(p.x, d.levelled.xreal) << what;
    EXPECT_GE(p.y, 0.0) << what;
    EXPECT_LE(p.y, d.levelled.yreal) << what;
    EXPECT_TRUE(std::isfinite(p.radius) && p.radius > 0.0) << what;
    EXPECT_GE(p.height, d.min_height) << what;
    EXPECT_LE(p.height, zmax - zmin) << what;
    EXPECT_TRUE(std::isfinite(p.width) && p.width > 0.0) << what;
  }
}

TEST(DetectSamples, GsfAndGwyOfTheSameScanGiveTheSameParticles) {
  TELENANO_REQUIRE_SAMPLES(dir);
  // A rough granular film (1 x 1 um, -8..10 nm, robust sigma about 2.4 nm):
  // at the automatic threshold (6 sigma, ~15 nm) nothing stands out; above
  // 3 nm its grains do.
  for (const double min_height : {0.0, 3e-9}) {
    const Detection a = detect_file(dir / "nanoafmr_kpg20080408.ch0.gsf", 0, min_height);
    const Detection b = detect_file(dir / "nanoafmr_kpg20080408.gwy", 0, min_height);
    expect_plausible(a, "gsf");
    ASSERT_EQ(a.particles.size(), b.particles.size()) << min_height;
    if (min_height > 0.0) {
      EXPECT_GT(a.particles.size(), 100u);
    } else {
      EXPECT_NEAR(a.noise_sigma, 2.4e-9, 0.3e-9);
      EXPECT_EQ(a.particles.size(), 0u);
    }
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
      EXPECT_NEAR(a.particles[i].x, b.particles[i].x, 1e-12) << i;
      EXPECT_NEAR(a.particles[i].y, b.particles[i].y, 1e-12) << i;
      EXPECT_NEAR(a.particles[i].radius, b.particles[i].radius, 1e-12) << i;
    }
  }
}

TEST(DetectSamples, TopostatsLandscapeGivesItsBumps) {
  TELENANO_REQUIRE_SAMPLES(dir);
  // A synthetic pattern (220 x 170 px over 1 x 1 um, -0.28..1.37 nm) of
  // bumps about 1 nm high on a noiseless flat.
  const Detection d = detect_file(dir / "topostats_file_landscape.gwy", 3, 0.0);
  expect_plausible(d, "landscape");
  EXPECT_GE(d.particles.size(), 20u);
  EXPECT_LE(d.particles.size(), 40u);
  for (const DetectedParticle& p : d.particles) {
    EXPECT_GT(p.height, 0.5e-9);
    EXPECT_LT(p.height, 1.7e-9);
  }
}

}  // namespace
}  // namespace telenano::objects
