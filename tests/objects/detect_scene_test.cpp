// The detected particles as a scene (detect_scene.cpp): overlaps, the file round trip.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "detect_fixtures.hpp"
#include "telenano/core/error.hpp"
#include "telenano/objects/scene_file.hpp"
#include "temp_path.hpp"

namespace telenano::objects {
namespace {

using namespace testing;

TEST(DetectedScene, WrittenSceneLoadsBackOnTheSubstrate) {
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

}  // namespace
}  // namespace telenano::objects
