#include "telenano/objects/detect.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/objects/detect_bench.hpp"
#include "telenano/objects/scene_file.hpp"
#include "telenano/surface/load_surface.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "temp_path.hpp"

namespace telenano::objects {
namespace {

constexpr double kPx = 4e-9;       // pixel of the generated scans [m]
constexpr double kTip = 20e-9;     // tip radius [m]
constexpr double kNoise = 0.1e-9;  // noise sigma [m]

// B.2: the base width of a sphere's image, 4 sqrt(rR) for R >= r, 2 (r + R) otherwise.
double dilated_width(double r, double tip) { return tip >= r ? 4.0 * std::sqrt(r * tip) : 2.0 * (r + tip); }

// 256 x 256 px over 1.024 um.
ImagedScan scan_of(std::vector<TrueParticle> ps, surface::Plane substrate = {}, double noise = kNoise,
                   std::uint64_t seed = 7) {
  return image_spheres(256, 256, 256 * kPx, 256 * kPx, substrate, std::move(ps), kTip, noise, seed);
}

// The detected particle nearest to (x, y), or nullptr when none lies within 2 px.
const DetectedParticle* nearest(const Detection& d, double x, double y) {
  const DetectedParticle* best = nullptr;
  double best_d = 2 * kPx;
  for (const DetectedParticle& p : d.particles) {
    const double e = std::hypot(p.x - x, p.y - y);
    if (e < best_d) {
      best_d = e;
      best = &p;
    }
  }
  return best;
}

const std::vector<TrueParticle> kThree = {{300e-9, 700e-9, 6e-9}, {650e-9, 620e-9, 10e-9}, {480e-9, 250e-9, 15e-9}};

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

TEST(DetectParticles, SeparatesTwoTouchingSpheres) {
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

TEST(DetectParticles, PlaneAndLinesLevelATiltedSubstrateNoneDoesNot) {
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

TEST(DetectParticles, PlaneLevellingTakesAnXTiltThatLinesLeave) {
  const ImagedScan scan = scan_of(kThree, {0.0, 0.04, 0.0});
  EXPECT_EQ(detect_particles(scan.map, {}, "scan").particles.size(), kThree.size());
}

TEST(DetectParticles, FilledSubstrateHasNoParticleLeftAndTheSceneRestoresThem) {
  const ImagedScan scan = scan_of(kThree);
  const Detection d = detect_particles(scan.map, {}, "scan");
  ASSERT_EQ(d.particles.size(), kThree.size());
  const surface::HeightMap substrate = fill_substrate(d);
  // The generated substrate is z = 0; the levelling moved it by the plane it
  // fitted, which the median gives.
  double worst = 0.0;
  for (const float z : substrate.data) worst = std::max(worst, std::abs(z - d.median));
  EXPECT_LT(worst, 6 * kNoise);
  double worst_in = 0.0;
  for (const std::uint32_t p : d.fill_pixels) worst_in = std::max(worst_in, std::abs(substrate.data[p] - d.median));
  EXPECT_LT(worst_in, 1.5 * kNoise);

  // The scene and the substrate as written and read back.
  const DetectedScene ds = detected_scene(d, substrate, "gold");
  ASSERT_EQ(ds.scene.spheres.size(), kThree.size());
  EXPECT_TRUE(ds.notes.empty());
  const auto scene_path = test::temp_path("restore.toml");
  const auto substrate_path = test::temp_path("restore.gsf");
  write_scene(scene_path, ds.scene);
  surface::write_gsf_file(substrate_path, substrate);
  const surface::HeightMap read = surface::load_surface(substrate_path.string()).channels.at(0);
  const Scene scene = load_scene_on(scene_path, read);
  std::filesystem::remove(scene_path);
  std::filesystem::remove(substrate_path);
  ASSERT_EQ(scene.spheres.size(), kThree.size());
  // Re-imaged with the same tip (B.2: the tip's centre rides R + r about
  // each sphere's centre), the scene on the substrate gives the scan back at
  // the apexes.
  for (const Sphere& s : scene.spheres) {
    const auto col = static_cast<std::size_t>(s.centre_S.x() / read.dx());
    const auto row = static_cast<std::size_t>(static_cast<double>(read.yres) - s.centre_S.y() / read.dy());
    double image = read.at(row, col);
    for (const Sphere& o : scene.spheres) {
      const double ex = read.x_of_col(col) - o.centre_S.x(), ey = read.y_of_row(row) - o.centre_S.y();
      const double reach = kTip + o.radius, d2 = ex * ex + ey * ey;
      if (d2 <= reach * reach) image = std::max(image, o.centre_S.z() + std::sqrt(reach * reach - d2) - kTip);
    }
    EXPECT_NEAR(image, d.levelled.at(row, col), 0.02 * 2 * s.radius + 4 * kNoise) << s.radius;
  }
}

TEST(DetectParticles, WrittenSceneLoadsBackOnTheSubstrate) {
  // Two spheres closer than touching allows (L < 2 sqrt(r1 r2)): the smaller is shrunk.
  const std::vector<TrueParticle> ps = {{500e-9, 500e-9, 10e-9}, {517e-9, 500e-9, 10e-9}, {300e-9, 300e-9, 8e-9}};
  const Detection d = detect_particles(scan_of(ps).map, {}, "scan");
  ASSERT_EQ(d.particles.size(), 3u);
  const surface::HeightMap substrate = fill_substrate(d);
  const DetectedScene ds = detected_scene(d, substrate, "gold");
  ASSERT_EQ(ds.scene.spheres.size(), 3u);
  ASSERT_EQ(ds.notes.size(), 1u);
  EXPECT_NE(ds.notes.front().find("to touch particle"), std::string::npos) << ds.notes.front();
  const auto path = test::temp_path("detected.toml");
  write_scene(path, ds.scene);
  const Scene loaded = load_scene_on(path, substrate);
  ASSERT_EQ(loaded.spheres.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(loaded.spheres[i].radius, ds.scene.spheres[i].radius);
    EXPECT_EQ(loaded.spheres[i].material, "gold");
  }
  std::filesystem::remove(path);
  EXPECT_THROW(detected_scene(d, substrate, "mithril"), InvalidParameter);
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

TEST(DetectBenchScan, IsFoundWholeAndTheResultIsDeterministic) {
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

}  // namespace
}  // namespace telenano::objects
