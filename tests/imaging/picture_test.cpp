// The operator's picture: a push leaves it stale where it changed the world;
// a rescan of that window finds the sphere where it went, keeps the rod it
// also saw, renews the window's cells and leaves the rest as it was.
#include "telenano/imaging/picture.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/imaging/world_image.hpp"

namespace telenano::imaging {
namespace {

// 1 um flat at 4 nm pixels; two 20 nm gold spheres and a 5 nm tube.
struct World {
  surface::HeightMap flat = surface::make_height_map(250, 250, 1e-6, 1e-6);
  objects::Scene scene;
  World() {
    scene.spheres.push_back({Vec3(300e-9, 300e-9, 20e-9), 20e-9, "gold"});
    scene.spheres.push_back({Vec3(700e-9, 700e-9, 20e-9), 20e-9, "latex"});
    scene.rods.push_back({Vec3(250e-9, 450e-9, 5e-9), Vec3(450e-9, 450e-9, 5e-9), 5e-9, "cnt", false});
  }
};

TEST(Picture, ARescanAfterAPushFindsTheSphereWhereItWent) {
  World w;
  Picture pic(w.flat, w.scene, 0.0);
  EXPECT_EQ(pic.cells_x(), 32u);
  // The push: sphere 0 goes 100 nm along +x; the world changed around its path.
  objects::Scene now = w.scene;
  now.spheres[0].centre_S.x() = 400e-9;
  pic.mark_changed(280e-9, 280e-9, 420e-9, 320e-9);
  const auto [sr, sc] = pic.cell_of(350e-9, 300e-9);
  EXPECT_TRUE(pic.stale(sr, sc));
  const auto [fr, fc] = pic.cell_of(700e-9, 700e-9);
  EXPECT_FALSE(pic.stale(fr, fc));

  // The rescan: a 300 nm window over the path and the tube, imaged ideally.
  const ScanWindow win{200e-9, 150e-9, 300e-9, 340e-9};
  TipSource tip;  // 10 nm, 20 deg
  const surface::HeightMap image = world_image(w.flat, now, win, 75, 85, tip);
  const RescanUpdate u = pic.apply_rescan(image, win, 12.5);
  EXPECT_EQ(u.detected, 1u);  // the tube's grain is the tube's
  EXPECT_EQ(u.moved, 1u);
  EXPECT_EQ(u.appeared, 0u);
  EXPECT_EQ(u.vanished, 0u);
  EXPECT_NEAR(u.largest_move, 100e-9, 4e-9);
  ASSERT_EQ(pic.scene().spheres.size(), 2u);
  ASSERT_EQ(pic.scene().rods.size(), 1u);
  const objects::Sphere& outside = pic.scene().spheres[0];  // kept first: it lay outside the window
  EXPECT_EQ(outside.material, "latex");
  EXPECT_NEAR(outside.centre_S.x(), 700e-9, 1e-15);
  const objects::Sphere& pushed = pic.scene().spheres[1];
  EXPECT_EQ(pushed.material, "gold");              // the known sphere, found again
  EXPECT_NEAR(pushed.centre_S.x(), 400e-9, 2e-9);  // half a pixel
  EXPECT_NEAR(pushed.centre_S.y(), 300e-9, 2e-9);
  EXPECT_NEAR(pushed.radius, 20e-9, 1e-9);
  EXPECT_FALSE(pic.stale(sr, sc));
  EXPECT_DOUBLE_EQ(pic.imaged_at(sr, sc), 12.5);
  EXPECT_DOUBLE_EQ(pic.imaged_at(fr, fc), 0.0);
  EXPECT_EQ(pic.version(), 1u);
  // The substrate under the sphere's old place is the flat again, the particle taken out.
  const auto [lo, hi] = pic.substrate().z_range();
  EXPECT_LT(hi - lo, 1e-9);
}

TEST(Picture, ARescanThatFindsNothingWhereASphereWasLosesIt) {
  World w;
  Picture pic(w.flat, w.scene, 0.0);
  objects::Scene now = w.scene;
  now.spheres.erase(now.spheres.begin() + 1);  // picked away
  const ScanWindow win{600e-9, 600e-9, 200e-9, 200e-9};
  const RescanUpdate u = pic.apply_rescan(world_image(w.flat, now, win, 50, 50, {}), win, 3.0);
  EXPECT_EQ(u.vanished, 1u);
  EXPECT_EQ(pic.scene().spheres.size(), 1u);
}

// The first test's rescan saw the tube where it was: the picture kept it.
TEST(Picture, ARescanOfATubeWhereItWasKeepsIt) {
  World w;
  Picture pic(w.flat, w.scene, 0.0);
  const ScanWindow win{200e-9, 350e-9, 300e-9, 200e-9};
  const RescanUpdate u = pic.apply_rescan(world_image(w.flat, w.scene, win, 75, 50, {}), win, 2.0);
  EXPECT_EQ(u.rods_found, 1u);
  EXPECT_EQ(u.rods_moved, 0u);
  EXPECT_EQ(u.detected, 0u) << "the tube's grain is no sphere";
  ASSERT_EQ(pic.scene().rods.size(), 1u);
  EXPECT_NEAR(pic.scene().rods[0].length(), 200e-9, 4e-9);  // a pixel
}

// A push moved the tube 60 nm and turned it 20 deg about its middle: the
// rescan finds it there, its ends within about a pixel (4 nm), its radius
// and material kept, its grain no sphere.
TEST(Picture, ARescanFindsAPushedTubeWhereItWentAndHowItTurned) {
  World w;
  Picture pic(w.flat, w.scene, 0.0);
  objects::Scene now = w.scene;
  const double turn = 20.0 * 3.14159265358979323846 / 180.0;
  const Vec3 mid(350e-9, 510e-9, 5e-9), half = 100e-9 * Vec3(std::cos(turn), std::sin(turn), 0.0);
  now.rods[0].end0_S = mid - half;
  now.rods[0].end1_S = mid + half;
  const ScanWindow win{200e-9, 380e-9, 300e-9, 260e-9};
  const RescanUpdate u = pic.apply_rescan(world_image(w.flat, now, win, 75, 65, {}), win, 4.0);
  EXPECT_EQ(u.rods_found, 1u);
  EXPECT_EQ(u.rods_moved, 1u);
  EXPECT_EQ(u.rods_vanished, 0u);
  EXPECT_EQ(u.appeared, 0u) << "the tube's grain is no sphere";
  ASSERT_EQ(pic.scene().rods.size(), 1u);
  const objects::Rod& seen = pic.scene().rods[0];
  EXPECT_EQ(seen.material, "cnt");
  EXPECT_EQ(seen.radius, 5e-9);
  std::printf("turned tube's ends found %.2f and %.2f nm off\n",
              1e9 * (seen.end0_S - now.rods[0].end0_S).head<2>().norm(),
              1e9 * (seen.end1_S - now.rods[0].end1_S).head<2>().norm());
  EXPECT_NEAR((seen.end0_S - now.rods[0].end0_S).head<2>().norm(), 0.0, 6e-9);
  EXPECT_NEAR((seen.end1_S - now.rods[0].end1_S).head<2>().norm(), 0.0, 6e-9);
  EXPECT_NEAR(seen.end0_S.z(), 5e-9, 0.5e-9) << "resting on the flat";
}

// The tube broke in two, the pieces 40 nm apart: the picture has two rods.
TEST(Picture, ARescanOfABrokenTubeFindsItsPieces) {
  World w;
  Picture pic(w.flat, w.scene, 0.0);
  objects::Scene now = w.scene;
  now.rods[0].end1_S.x() = 330e-9;
  objects::Rod second = w.scene.rods[0];
  second.end0_S.x() = 370e-9;
  now.rods.push_back(second);
  const ScanWindow win{200e-9, 350e-9, 300e-9, 200e-9};
  const RescanUpdate u = pic.apply_rescan(world_image(w.flat, now, win, 75, 50, {}), win, 5.0);
  EXPECT_EQ(u.rods_found, 2u);
  EXPECT_EQ(u.appeared, 0u);
  ASSERT_EQ(pic.scene().rods.size(), 2u);
  double total = 0.0;
  for (const objects::Rod& r : pic.scene().rods) total += r.length();
  EXPECT_NEAR(total, 160e-9, 8e-9);  // a pixel per piece
}

// The world's elastic tubes are chains of joined segments: a pushed chain
// is found as one, its segments along the grain.
TEST(Picture, ARescanFindsAPushedChainAsOneRod) {
  World w;
  objects::Scene chained = w.scene;
  chained.rods.clear();
  for (int k = 0; k < 4; ++k) {
    const double x0 = 250e-9 + 50e-9 * k;
    chained.rods.push_back({Vec3(x0, 450e-9, 5e-9), Vec3(x0 + 50e-9, 450e-9, 5e-9), 5e-9, "cnt", k > 0});
  }
  Picture pic(w.flat, chained, 0.0);
  objects::Scene now = chained;
  for (objects::Rod& r : now.rods) {  // 40 nm along +y
    r.end0_S.y() += 40e-9;
    r.end1_S.y() += 40e-9;
  }
  const ScanWindow win{200e-9, 380e-9, 300e-9, 200e-9};
  const RescanUpdate u = pic.apply_rescan(world_image(w.flat, now, win, 75, 50, {}), win, 6.0);
  EXPECT_EQ(u.rods_found, 1u);
  EXPECT_EQ(u.rods_moved, 1u);
  ASSERT_EQ(pic.scene().rods.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(pic.scene().rods[k].end0_S.y(), 490e-9, 2e-9);
    EXPECT_NEAR(pic.scene().rods[k].end0_S.x(), now.rods[k].end0_S.x(), 3e-9);
    EXPECT_EQ(pic.scene().rods[k].joined, k > 0);
  }
}

TEST(Picture, AnImageThatIsNotTheWindowsIsRefused) {
  World w;
  Picture pic(w.flat, w.scene, 0.0);
  const surface::HeightMap image = surface::make_height_map(50, 50, 200e-9, 200e-9);
  EXPECT_THROW(pic.apply_rescan(image, {0.0, 0.0, 300e-9, 300e-9}, 1.0), InvalidParameter);
  EXPECT_THROW(pic.apply_rescan(image, {900e-9, 900e-9, 200e-9, 200e-9}, 1.0), InvalidParameter);
  EXPECT_EQ(pic.version(), 0u);
}

}  // namespace
}  // namespace telenano::imaging
