// The substrate without the particles (substrate_fill.cpp), and the scene on it giving the scan back.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "detect_fixtures.hpp"
#include "telenano/objects/scene_file.hpp"
#include "telenano/surface/load_surface.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "temp_path.hpp"

namespace telenano::objects {
namespace {

using namespace testing;

TEST(SubstrateFill, FilledSubstrateHasNoParticleLeftAndTheSceneRestoresThem) {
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

}  // namespace
}  // namespace telenano::objects
