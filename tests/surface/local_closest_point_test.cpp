#include "telenano/surface/local_closest_point.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::surface {
namespace {

constexpr double kR = 30e-9;  // sphere radius [m]
// The reference: a dense global search (64^2 scan, 200 iterations).
const ClosestPointOptions kDense{1e-6, Interpolation::kBicubic, 64, 200};

HeightMap tilted_plane() {
  HeightMap m = make_height_map(128, 128, 1e-6, 1e-6);
  for (std::size_t r = 0; r < m.yres; ++r)
    for (std::size_t c = 0; c < m.xres; ++c) m.set(r, c, 0.2 * m.x_of_col(c));
  return m;
}

HeightMap steps() {
  StepsParams sp;
  sp.step_height = 2e-9;
  sp.angle = 0.3;
  return make_steps(sp);  // 256^2 over 1 um: 2 nm steps every 100 nm, 5 nm edges
}

HeightMap tips() { return make_tips({.xres = 256, .yres = 256, .xreal = 3e-6, .yreal = 3e-6}); }

double distance(const Vec3& centre, const LocalClosestPoint& r) { return (centre - r.q_S).norm(); }

// A cold start runs the global search and keeps the better of it and the
// local search from the point below; the separation is signed like the
// global search's.
TEST(LocalClosestPoint, ColdStartIsAtLeastTheGlobalSearch) {
  const LocalSearchOptions options;
  struct Case {
    HeightMap map;
    Vec3 foot;  // a point of the map's plane [m], the sphere placed 1 nm above it
  };
  const Case cases[] = {{tilted_plane(), Vec3(0.5e-6, 0.5e-6, 0.1e-6)},
                        {steps(), Vec3(0.402e-6, 0.5e-6, 0.0)},
                        {tips(), Vec3(1.5e-6 + 40e-9, 1.5e-6, 0.0)}};
  for (const Case& c : cases) {
    const double z = sample_bicubic(c.map, c.foot.x(), c.foot.y()).z;
    const Vec3 centre(c.foot.x(), c.foot.y(), z + kR + 1e-9);
    ClosestPointWarmStart start;
    const LocalClosestPoint r = local_closest_point_to_sphere(c.map, centre, kR, options, start);
    const ClosestPoint global = closest_point_to_sphere(c.map, centre, kR, options.global);
    EXPECT_TRUE(r.global_search);
    EXPECT_LE(distance(centre, r), global.distance + 1e-18);
    EXPECT_NEAR(r.separation, distance(centre, r) - kR, 1e-18);
    EXPECT_NEAR((r.normal_S.norm()), 1.0, 1e-12);
    EXPECT_TRUE(start.have_point);
    EXPECT_EQ(start.q_S, r.q_S);
    EXPECT_EQ(start.centre_S, centre);
    const ClosestPoint dense = closest_point_to_sphere(c.map, centre, kR, kDense);
    EXPECT_NEAR(distance(centre, r), dense.distance, 1e-12);
  }
  // With the centre below the surface the distance counts negative.
  const HeightMap plane = tilted_plane();
  const Vec3 inside(0.5e-6, 0.5e-6, 0.1e-6 - 5e-9);
  ClosestPointWarmStart start;
  const LocalClosestPoint r = local_closest_point_to_sphere(plane, inside, kR, options, start);
  EXPECT_NEAR(r.separation, -distance(inside, r) - kR, 1e-18);
  EXPECT_LT(r.separation, -kR);
}

// A sphere sliding 0.2 nm a call, 1 nm above the surface, across steps and
// over a tip's apex: warm-started, the search agrees with a dense global
// search, takes about one sample a call, runs no global search and
// allocates nothing.
TEST(LocalClosestPoint, WarmStartFollowsASlidingSphere) {
  const LocalSearchOptions options;
  struct Case {
    const char* name;
    HeightMap map;
    double x0, x1, y;  // the line [m]
  };
  const Case cases[] = {{"steps", steps(), 0.2e-6, 0.8e-6, 0.5e-6},
                        {"tips", tips(), 1.5e-6 - 0.15e-6, 1.5e-6 + 0.15e-6, 1.5e-6}};
  ASSERT_TRUE(alloc_hook_installed());
  for (const Case& c : cases) {
    ClosestPointWarmStart start;
    int calls = 0, samples = 0, globals = 0;
    double worst = 0.0;
    for (double x = c.x0; x < c.x1; x += 0.2e-9) {
      const double z = height_bicubic(c.map, x, c.y);
      const Vec3 centre(x, c.y, z + kR + 1e-9);
      LocalClosestPoint r;
      {
        AllocationGuard guard;
        r = local_closest_point_to_sphere(c.map, centre, kR, options, start);
        ASSERT_EQ(guard.count(), 0u);
      }
      if (calls > 0) {
        samples += r.samples;
        globals += r.global_search ? 1 : 0;
      }
      ++calls;
      if (calls % 37 == 0) {
        const ClosestPoint dense = closest_point_to_sphere(c.map, centre, kR, kDense);
        worst = std::max(worst, std::abs(distance(centre, r) - dense.distance));
      }
    }
    const double per_call = static_cast<double>(samples) / (calls - 1);
    std::printf("%s: %d calls, %.3f samples a call, %d global searches, worst distance %.2e m\n", c.name, calls,
                per_call, globals, worst);
    EXPECT_LT(worst, 1e-12) << c.name;
    EXPECT_LT(per_call, 2.0) << c.name;
    EXPECT_EQ(globals, 0) << c.name;
  }
}

// Far above (clearance > near_field) only the point below is sampled: the
// vertical clearance bounds the gap, and that point is the next start.
TEST(LocalClosestPoint, FarAboveSamplesOnlyThePointBelow) {
  const HeightMap map = steps();
  const LocalSearchOptions options;
  const double x = 0.3e-6, y = 0.5e-6, z = height_bicubic(map, x, y);
  const Vec3 centre(x, y, z + kR + 2 * options.near_field);
  ClosestPointWarmStart start;
  const LocalClosestPoint r = local_closest_point_to_sphere(map, centre, kR, options, start);
  EXPECT_FALSE(r.global_search);
  EXPECT_EQ(r.samples, 1);
  EXPECT_EQ(r.separation, centre.z() - z - kR);
  EXPECT_EQ(r.q_S, Vec3(x, y, z));
  EXPECT_EQ(r.normal_S, sample_bicubic(map, x, y).normal_S);
  EXPECT_TRUE(start.have_point && start.q_sample_valid);
  // Coming down from there, the first search near the surface is warm.
  const Vec3 near(x, y, z + kR + 1e-9);
  const LocalClosestPoint down = local_closest_point_to_sphere(map, near, kR, options, start);
  EXPECT_FALSE(down.global_search);
  EXPECT_NEAR(down.separation, closest_point_to_sphere(map, near, kR, kDense).separation, 1e-12);
}

// Forgetting the start (a surface swap) sends the next search global.
TEST(LocalClosestPoint, AColdStartAgainRunsTheGlobalSearch) {
  const HeightMap map = tilted_plane();
  const LocalSearchOptions options;
  ClosestPointWarmStart start;
  const Vec3 centre(0.5e-6, 0.5e-6, 0.1e-6 + kR + 1e-9);
  EXPECT_TRUE(local_closest_point_to_sphere(map, centre, kR, options, start).global_search);
  EXPECT_FALSE(local_closest_point_to_sphere(map, centre, kR, options, start).global_search);
  start.have_point = false;
  EXPECT_TRUE(local_closest_point_to_sphere(map, centre, kR, options, start).global_search);
}

}  // namespace
}  // namespace telenano::surface
