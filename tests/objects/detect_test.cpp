// detect_particles as a whole (detect.cpp); its steps have their own files.
#include "telenano/objects/detect.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "detect_fixtures.hpp"
#include "samples.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/load_surface.hpp"

namespace telenano::objects {
namespace {

using namespace testing;

TEST(DetectParticles, FindsKnownSpheresAtSubPixelCentresWithRadiusFromHeight) {
  // Centres off the pixel grid, so that the sub-pixel fit is tested.
  std::vector<TrueParticle> ps = kThree;
  ps[0].x += 1.3e-9;
  ps[1].y -= 0.9e-9;
  const ImagedScan scan = scan_of(ps);
  const Detection d = detect_particles(scan.map, {}, "scan");
  ASSERT_EQ(d.particles.size(), ps.size());
  EXPECT_NEAR(d.noise_sigma, kNoise, 0.1 * kNoise);
  EXPECT_NEAR(d.min_height, kAutoMinHeightSigmas * d.noise_sigma, 1e-15);
  for (const TrueParticle& t : ps) {
    const DetectedParticle* p = nearest(d, t.x, t.y);
    ASSERT_NE(p, nullptr) << t.x << ", " << t.y;
    EXPECT_NEAR(p->x, t.x, 0.2 * kPx);
    EXPECT_NEAR(p->y, t.y, 0.2 * kPx);
    EXPECT_NEAR(p->radius, t.radius, 0.03 * t.radius);
    EXPECT_NEAR(p->height, 2 * t.radius, 0.06 * t.radius);
    EXPECT_NEAR(p->radius, 0.5 * p->height, 1e-18);
    // The width is the tip-dilated one, far more than the diameter.
    EXPECT_NEAR(p->width, dilated_width(t.radius, kTip), 0.08 * dilated_width(t.radius, kTip)) << t.radius;
    EXPECT_GT(p->width, 2.4 * t.radius);
  }
}

TEST(DetectParticles, WidthOfASphereLargerThanTheTipIsTwiceTheirRadii) {
  // R < r (B.2): the tip's shank draws vertical walls, W = 2 (r + R).
  const std::vector<TrueParticle> ps = {{500e-9, 500e-9, 20e-9}};
  const ImagedScan scan = image_spheres(256, 256, 256 * kPx, 256 * kPx, {}, ps, 5e-9, kNoise, 3);
  const Detection d = detect_particles(scan.map, {}, "scan");
  ASSERT_EQ(d.particles.size(), 1u);
  EXPECT_NEAR(d.particles[0].radius, 20e-9, 0.03 * 20e-9);
  EXPECT_NEAR(d.particles[0].width, dilated_width(20e-9, 5e-9), 0.08 * dilated_width(20e-9, 5e-9));
}

TEST(DetectParticles, NoiseAloneGivesNoParticle) {
  const Detection d = detect_particles(scan_of({}).map, {}, "scan");
  EXPECT_EQ(d.particles.size(), 0u);
}

TEST(DetectParticles, MinHeightDropsTheLowerParticles) {
  DetectOptions o;
  o.min_height = 15e-9;  // keeps r = 10 and 15 nm (heights 20, 30 nm), not r = 6 nm
  const Detection d = detect_particles(scan_of(kThree).map, o, "scan");
  ASSERT_EQ(d.particles.size(), 2u);
  EXPECT_EQ(nearest(d, kThree[0].x, kThree[0].y), nullptr);
}

TEST(DetectParticles, RejectsBadInput) {
  surface::HeightMap phase = scan_of(kThree).map;
  phase.z_unit = "deg";
  try {
    (void)detect_particles(phase, {}, "scan.gwy");
    FAIL() << "a z unit in degrees was accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("scan.gwy"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("deg"), std::string::npos) << e.what();
  }
  for (const double bad : {-1e-9, std::numeric_limits<double>::quiet_NaN()}) {
    DetectOptions o;
    o.min_height = bad;
    EXPECT_THROW((void)detect_particles(scan_of(kThree).map, o, "scan"), InvalidParameter);
  }
  EXPECT_THROW((void)detect_levelling_by_name("cubic"), InvalidParameter);
}

TEST(DetectParticles, TheBenchScanIsFoundWholeAndTheResultIsDeterministic) {
  const ImagedScan scan = make_detect_bench_scan(1024, 3);
  ASSERT_GT(scan.particles.size(), 50u);
  const Detection d = detect_particles(scan.map, {}, "bench");
  ASSERT_EQ(d.particles.size(), scan.particles.size());
  std::size_t radius_ok = 0;
  for (const TrueParticle& t : scan.particles) {
    const DetectedParticle* p = nearest(d, t.x, t.y);
    ASSERT_NE(p, nullptr);
    EXPECT_NEAR(p->x, t.x, 0.3 * kPx);
    EXPECT_NEAR(p->y, t.y, 0.3 * kPx);
    if (std::abs(p->radius - t.radius) < 0.05 * t.radius) ++radius_ok;
  }
  EXPECT_EQ(radius_ok, scan.particles.size());
  const Detection again = detect_particles(scan.map, {}, "bench");
  ASSERT_EQ(again.particles.size(), d.particles.size());
  for (std::size_t i = 0; i < d.particles.size(); ++i) {
    EXPECT_EQ(again.particles[i].x, d.particles[i].x);
    EXPECT_EQ(again.particles[i].radius, d.particles[i].radius);
  }
}

// The real scans of ../shared/afm-samples (tests/support/samples.hpp).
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
    // A fitted apex may stand a little above the highest sample (at most
    // half its drop to its neighbours), on a flat-topped bump too.
    EXPECT_LE(p.height, 1.05 * (zmax - zmin)) << what;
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
  // flat-topped bumps and ridges about 1 to 1.6 nm high on a noiseless flat.
  const Detection d = detect_file(dir / "topostats_file_landscape.gwy", 3, 0.0);
  expect_plausible(d, "landscape");
  EXPECT_GE(d.particles.size(), 20u);
  EXPECT_LE(d.particles.size(), 40u);
  for (const DetectedParticle& p : d.particles) {
    EXPECT_GT(p.height, 0.5e-9);
    EXPECT_LT(p.height, 1.75e-9);
  }
}

}  // namespace
}  // namespace telenano::objects
