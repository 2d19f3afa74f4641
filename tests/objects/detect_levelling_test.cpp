// The levelling choice and the robust level and noise (detect_levelling.cpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "detect_fixtures.hpp"
#include "telenano/surface/processing.hpp"

namespace telenano::objects {
namespace {

using namespace testing;

TEST(DetectLevelling, PlaneAndLinesLevelATiltedSubstrateNoneDoesNot) {
  // Tilted along y (the slow scan axis): 40 nm over the scan, more than the particles' heights.
  const ImagedScan scan = scan_of(kThree, {5e-9, 0.0, 0.04});
  for (const DetectLevelling how : {DetectLevelling::kPlane, DetectLevelling::kLines}) {
    DetectOptions o;
    o.levelling = how;
    const Detection d = detect_particles(scan.map, o, "scan");
    ASSERT_EQ(d.particles.size(), kThree.size()) << detect_levelling_name(how);
    for (const TrueParticle& t : kThree) {
      const DetectedParticle* p = nearest(d, t.x, t.y);
      ASSERT_NE(p, nullptr) << detect_levelling_name(how);
      EXPECT_NEAR(p->radius, t.radius, 0.04 * t.radius) << detect_levelling_name(how);
    }
  }
  DetectOptions none;
  none.levelling = DetectLevelling::kNone;
  const Detection d = detect_particles(scan.map, none, "scan");
  bool all_right = d.particles.size() == kThree.size();
  for (const TrueParticle& t : kThree) all_right = all_right && nearest(d, t.x, t.y) != nullptr;
  EXPECT_FALSE(all_right) << "a 40 nm tilt left in place cannot give the particles";
  // On a flat substrate, none finds them too.
  EXPECT_EQ(detect_particles(scan_of(kThree).map, none, "scan").particles.size(), kThree.size());
}

TEST(DetectLevelling, PlaneLevellingTakesAnXTiltThatLinesLeave) {
  const ImagedScan scan = scan_of(kThree, {0.0, 0.04, 0.0});
  EXPECT_EQ(detect_particles(scan.map, {}, "scan").particles.size(), kThree.size());
}

TEST(DetectLevelling, RobustLevelOfNoiseIsItsSigma) {
  const ImagedScan noise = scan_of({}, {2e-9, 0.0, 0.0}, kNoise);
  const RobustLevel l = robust_level(noise.map);
  EXPECT_NEAR(l.median, 2e-9, 0.02 * kNoise);
  EXPECT_NEAR(l.sigma, kNoise, 0.03 * kNoise);
}

TEST(DetectLevelling, ParticlesInOneCornerDoNotTiltThePlane) {
  // Nine 15 nm spheres in the top-left corner of a tilted substrate.
  std::vector<TrueParticle> ps;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) ps.push_back({(80.0 + 100 * i) * 1e-9, (700.0 + 100 * j) * 1e-9, 15e-9});
  const ImagedScan scan = scan_of(ps, {0.0, 0.01, -0.02});
  // The substrate's medians in 16 x 16 patches away from the particles:
  // the top-right, bottom-left and bottom-right corners and the left edge below them.
  const auto worst_gap = [](const surface::HeightMap& m) {
    const auto patch = [&](std::size_t r0, std::size_t c0) {
      std::vector<double> v;
      for (std::size_t r = r0; r < r0 + 16; ++r)
        for (std::size_t c = c0; c < c0 + 16; ++c) v.push_back(m.at(r, c));
      std::nth_element(v.begin(), v.begin() + 128, v.end());
      return v[128];
    };
    const double z[4] = {patch(0, 240), patch(240, 0), patch(240, 240), patch(110, 0)};
    return *std::max_element(z, z + 4) - *std::min_element(z, z + 4);
  };
  surface::HeightMap ours = scan.map;
  level_for_detection(ours, DetectLevelling::kPlane);
  EXPECT_LT(worst_gap(ours), 0.3 * kNoise);
  // The plane through every sample is tilted by the particles.
  surface::HeightMap plain = scan.map;
  surface::level_plane(plain);
  EXPECT_GT(worst_gap(plain), 3 * kNoise) << worst_gap(plain);
}

}  // namespace
}  // namespace telenano::objects
