#include "telenano/surface/closest_point.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::surface {
namespace {

HeightMap flat(double z) {
  HeightMap m = make_height_map(64, 64, 1e-6, 1e-6);
  for (Sample& v : m.data) v = static_cast<Sample>(z);
  return m;
}

TEST(ClosestPoint, FlatSurfaceGivesTheFootAndSignedSeparation) {
  const HeightMap m = flat(1e-8);
  const double z = m.at(0, 0);  // 1e-8 as the float sample holds it
  const ClosestPoint above = closest_point_to_sphere(m, Vec3(4e-7, 5e-7, 6e-8), 2e-8);
  EXPECT_NEAR(above.q_S.x(), 4e-7, 1e-15);
  EXPECT_NEAR(above.q_S.z(), z, 1e-20);
  EXPECT_NEAR(above.distance, 6e-8 - z, 1e-18);
  EXPECT_NEAR(above.separation, 6e-8 - z - 2e-8, 1e-18);
  EXPECT_NEAR(above.normal_S.z(), 1.0, 1e-15);
  const ClosestPoint inside = closest_point_to_sphere(m, Vec3(4e-7, 5e-7, 5e-9), 2e-8);
  EXPECT_NEAR(inside.separation, 5e-9 - z - 2e-8, 1e-18);  // centre below the surface
}

TEST(ClosestPoint, TiltedPlaneMatchesTheAnalyticFoot) {
  // z = 0.5 x: the foot of p on the plane is p - ((n.p) ) n.
  HeightMap m = make_height_map(128, 128, 1e-6, 1e-6);
  for (std::size_t r = 0; r < m.yres; ++r)
    for (std::size_t c = 0; c < m.xres; ++c) m.set(r, c, 0.5 * m.x_of_col(c));
  const Vec3 p(5e-7, 5e-7, 4e-7);
  const Vec3 n = Vec3(-0.5, 0.0, 1.0).normalized();
  const double d = n.dot(p);
  const ClosestPoint cp = closest_point_to_sphere(m, p, 1e-8);
  EXPECT_TRUE(cp.converged);
  // The float samples hold the plane to half an ulp: 2^-25 * 5e-7 m = 1.5e-14 m
  // in height, and over the 7.8 nm pixels up to ~4e-6 in slope.
  EXPECT_NEAR(cp.distance, d, 3e-14);
  EXPECT_NEAR((cp.q_S - (p - d * n)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((cp.normal_S - n).norm(), 0.0, 4e-6);
}

TEST(ClosestPoint, FindsTheTipApexBesideTheSphere) {
  // Sphere beside a cone: the closest point is on the flank, not below p.
  const HeightMap tips = make_tips({.xres = 256, .yres = 256, .xreal = 3e-6, .yreal = 3e-6});
  const Vec3 p(1.5e-6 + 3e-7, 1.5e-6, 6e-7);
  const ClosestPoint cp = closest_point_to_sphere(tips, p, 1e-8);
  const double below = p.z() - sample(tips, p.x(), p.y(), Interpolation::kBicubic).z;
  EXPECT_LT(cp.distance, below * 0.9);
  // Brute force on the pixel grid bounds it from above.
  double best = 1e9;
  for (std::size_t r = 0; r < tips.yres; ++r)
    for (std::size_t c = 0; c < tips.xres; ++c)
      best = std::min(best, (Vec3(tips.x_of_col(c), tips.y_of_row(r), tips.at(r, c)) - p).norm());
  EXPECT_LE(cp.distance, best + 1e-12);
  EXPECT_GT(cp.distance, best - tips.dx());
}

TEST(ClosestPoint, IsAllocationFree) {
  const HeightMap m = make_rough({.xres = 64, .yres = 64});
  double acc = 0.0;
  AllocationGuard guard;
  for (int i = 0; i < 50; ++i) acc += closest_point_to_sphere(m, Vec3(1e-8 * i, 5e-7, 3e-9), 5e-9).separation;
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_TRUE(std::isfinite(acc));
}

}  // namespace
}  // namespace telenano::surface
