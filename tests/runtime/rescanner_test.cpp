// Local rescans in a session: the scripted operator pushes a gold sphere;
// when it comes to rest a rescan around it is run while the session holds
// the operator; the picture then has the sphere where the slave left it,
// and the hand's force comes back without a step.
#include "telenano/runtime/rescanner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "sphere_push.hpp"
#include "telenano/core/error.hpp"
#include "telenano/runtime/object_replica.hpp"
#include "telenano/runtime/session_rescans.hpp"
#include "telenano/runtime/teleop_stack.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "temp_path.hpp"

namespace telenano::runtime {
namespace {

TEST(Rescanner, AfterAPushTheRescanShowsTheSphereWhereItWentAndTheForceComesBackSmoothly) {
  const auto flat = test::temp_path("rescan-flat.gsf");
  surface::write_gsf_file(flat, surface::make_height_map(128, 128, 2e-6, 2e-6));
  TeleopStack stack(test::sphere_push_config(flat, 60e-9, 6.0));  // 60 nm, then held
  Session& s = stack.session();
  ObjectReplica replica(stack.object_world());
  RescanSettings settings;  // 64 lines at 8 lines/s: 8 s
  Rescanner rescanner(stack.config().afm, stack.scan(), stack.objects(), settings);
  RescanDriver driver(s, rescanner);
  std::vector<double> force;  // |f_DM| each tick [N]
  std::vector<bool> held;
  bool asked = false;
  for (int i = 0; i < 12000; ++i) {
    s.tick();
    replica.follow(s);
    // The push is over once nothing has moved for 0.5 s: rescan where it went.
    if (replica.moved() && s.latest().t > replica.last_motion() + 0.5 && !asked) {
      rescanner.picture().mark_changed(replica.moved_min().x(), replica.moved_min().y(), replica.moved_max().x(),
                                       replica.moved_max().y());
      const Vec3 c = 0.5 * (replica.moved_min() + replica.moved_max());
      driver.request(rescanner.window_around(c.x(), c.y()), "after push");
      replica.clear_motion();
      asked = true;
    }
    (void)driver.poll(stack.scan(), replica.scene());
    force.push_back(s.latest().out.f_DM.norm());
    held.push_back(s.latest().paused);
  }
  ASSERT_TRUE(asked) << "the sphere never came to rest";
  ASSERT_EQ(rescanner.rescans().size(), 1u);
  EXPECT_FALSE(driver.busy());
  const Rescan& r = rescanner.rescans().front();
  EXPECT_NEAR(r.seconds, 65.0 / 8.0, 1e-9);  // the landing line and 64
  // The picture has the sphere where the slave left it.
  const Vec3 truth = to_vec3(replica.states()[0].end0_S);
  std::printf("update: detected %zu moved %zu appeared %zu vanished %zu\n", r.update.detected, r.update.moved,
              r.update.appeared, r.update.vanished);
  for (const auto& sp : rescanner.picture().scene().spheres)
    std::printf("  sphere %.2f %.2f %.2f r %.2f nm\n", sp.centre_S.x() * 1e9, sp.centre_S.y() * 1e9,
                sp.centre_S.z() * 1e9, sp.radius * 1e9);
  ASSERT_EQ(rescanner.picture().scene().spheres.size(), 1u);
  const Vec3 seen = rescanner.picture().scene().spheres[0].centre_S;
  const double px = r.window.width / 64.0;
  std::printf("sphere moved %.1f nm; picture %.2f, %.2f nm off the truth (pixel %.2f nm)\n", (truth.x() - 1e-6) * 1e9,
              (seen.x() - truth.x()) * 1e9, (seen.y() - truth.y()) * 1e9, px * 1e9);
  EXPECT_GT(truth.x() - 1e-6, 20e-9);  // it was pushed
  EXPECT_NEAR(seen.x(), truth.x(), px);
  EXPECT_NEAR(seen.y(), truth.y(), px);
  EXPECT_EQ(r.update.moved, 1u);
  // The hold: no force while it lasts, as long as the scan took (ticks of 1 ms).
  std::size_t held_ticks = 0, first = 0, last = 0;
  for (std::size_t i = 0; i < held.size(); ++i) {
    if (!held[i]) continue;
    if (held_ticks++ == 0) first = i;
    last = i;
    EXPECT_EQ(force[i], 0.0) << "tick " << i;
  }
  EXPECT_NEAR(static_cast<double>(held_ticks) * 1e-3, r.seconds, 0.01);
  // The release: the force comes back over the fade. Its first tick is a
  // 1 / 300 of the force, and no tick after it steps more than the contact
  // itself did in the same time before the hold (the tip leans on a sphere
  // whose contact flickers).
  const std::size_t fade_ticks = static_cast<std::size_t>(settings.fade / 1e-3);
  const auto largest_step = [&](std::size_t from, std::size_t to) {
    double m = 0.0;
    for (std::size_t i = from; i < to; ++i) m = std::max(m, std::abs(force[i] - force[i - 1]));
    return m;
  };
  const double before = largest_step(first - fade_ticks, first);
  const double release = largest_step(last + 2, last + 1 + fade_ticks);
  std::printf("force before the hold %.4g N, after the fade %.4g N; largest step %.3g N on release, %.3g N before\n",
              force[first - 1], force[last + fade_ticks + 1], release, before);
  // The force scale is the contact's: one sample before the hold or, since the
  // contact flickers, its largest step then, whichever is larger (one sample
  // alone can fall in a flicker's low: 2 mN before the hold against 18 mN
  // after the fade with the lateral channel's 7.6 nN free-space noise).
  EXPECT_LT(force[last + 1], 2.0 * std::max(force[first - 1], before) / static_cast<double>(fade_ticks));
  EXPECT_LE(release, before);
}

TEST(Rescanner, AHoldInASteadyContactGivesTheForceBackAlongTheFade) {
  const auto flat = test::temp_path("rescan-press.gsf");
  surface::write_gsf_file(flat, surface::make_height_map(128, 128, 2e-6, 2e-6));
  StackConfig c = test::sphere_push_config(flat, 0.0, 30.0);
  c.objects = {};
  c.passivity = false;
  // Down 5 nm into the flat over a second, then held there: a steady press
  // (the device's y is up, S's z).
  const Vec3 down(0.0, -5e-9 / c.position_scale, 0.0);
  c.waypoints = {{0.0, Vec3::Zero(), master::kButtonDeadman},
                 {1.0, down, master::kButtonDeadman},
                 {30.0, down, master::kButtonDeadman}};
  TeleopStack stack(c);
  Session& s = stack.session();
  RescanSettings settings;
  settings.line_rate = 64.0;  // 1 s: the flat has nothing to show
  Rescanner rescanner(c.afm, stack.scan(), {}, settings);
  RescanDriver driver(s, rescanner);
  std::vector<double> fz;  // the hand's force along the device's up [N]
  std::vector<bool> held;
  for (int i = 0; i < 4000; ++i) {
    s.tick();
    if (i == 2000) driver.request(rescanner.window_around(1e-6, 1e-6), "tip");
    (void)driver.poll(stack.scan(), {});
    fz.push_back(s.latest().out.f_DM.y());
    held.push_back(s.latest().paused);
  }
  ASSERT_EQ(rescanner.rescans().size(), 1u);
  std::size_t first = held.size(), last = 0;
  for (std::size_t i = 0; i < held.size(); ++i) {
    if (held[i]) {
      first = std::min(first, i);
      last = i;
    }
  }
  ASSERT_LT(first, last);
  const auto fade_ticks = static_cast<std::size_t>(settings.fade / 1e-3);
  // The press and its noise (the sensor's, scaled to the hand) before the hold.
  double mean = 0.0, sq = 0.0;
  for (std::size_t i = first - fade_ticks; i < first; ++i) mean += fz[i] / static_cast<double>(fade_ticks);
  for (std::size_t i = first - fade_ticks; i < first; ++i) sq += (fz[i] - mean) * (fz[i] - mean);
  const double sigma = std::sqrt(sq / static_cast<double>(fade_ticks));
  ASSERT_GT(mean, 10.0 * sigma);  // a real press to give back
  // After the fade the press is back (less what the z drift changed in the
  // hold); on the way it follows the straight fade to within the noise.
  double back = 0.0;
  for (std::size_t i = last + fade_ticks + 1; i < last + 2 * fade_ticks + 1; ++i)
    back += fz[i] / static_cast<double>(fade_ticks);
  double worst = 0.0;  // [N]
  for (std::size_t k = 1; k <= fade_ticks; ++k) {
    const double ramp = back * static_cast<double>(k) / static_cast<double>(fade_ticks);
    worst = std::max(worst, std::abs(fz[last + k] - ramp));
  }
  std::printf("press %.4g N (noise %.2g N), %.4g N after the hold; the fade within %.2g N of its line\n", mean, sigma,
              back, worst);
  EXPECT_NEAR(back, mean, 5.0 * sigma + 0.05 * mean);
  EXPECT_LT(worst, 5.0 * sigma);
  EXPECT_LT(std::abs(fz[last + 1]), 5.0 * sigma + mean / static_cast<double>(fade_ticks));  // no step on release
}

TEST(Rescanner, BadSettingsAreNamed) {
  const surface::HeightMap flat = surface::make_height_map(32, 32, 1e-6, 1e-6);
  RescanSettings bad;
  bad.px = 4;
  EXPECT_THROW(Rescanner({}, flat, {}, bad), InvalidParameter);
  bad = {};
  bad.fade = -1.0;
  EXPECT_THROW(Rescanner({}, flat, {}, bad), InvalidParameter);
}

TEST(Rescanner, NewSettingsApplyToTheNextRescanAndBadOnesLeaveTheOld) {
  const surface::HeightMap flat = surface::make_height_map(32, 32, 1e-6, 1e-6);
  Rescanner r({}, flat, {});
  RescanSettings s;
  s.px = 32;
  s.size = 200e-9;
  s.line_rate = 50.0;
  s.picture.age_cells = 4;  // not taken: the picture keeps its grid
  r.set_settings(s);
  EXPECT_EQ(r.settings().px, 32u);
  EXPECT_EQ(r.settings().scan.line_rate, 50.0);
  EXPECT_EQ(r.settings().picture.age_cells, RescanSettings{}.picture.age_cells);
  EXPECT_NEAR(r.window_around(0.5e-6, 0.5e-6).width, 200e-9, 1e-18);
  s.px = 2;
  EXPECT_THROW(r.set_settings(s), InvalidParameter);
  EXPECT_EQ(r.settings().px, 32u);
}

TEST(SessionRescans, ANewPolicyIsCheckedAndFollowTakesTheFeed) {
  const auto flat = test::temp_path("rescan-policy.gsf");
  surface::write_gsf_file(flat, surface::make_height_map(64, 64, 2e-6, 2e-6));
  StackConfig c = test::sphere_push_config(flat, 0.0, 5.0);
  TeleopStack stack(c);
  SessionRescans rescans(stack.session(), stack.scan(), stack.object_world(), c.afm, {}, {});
  EXPECT_FALSE(rescans.policy().after_push);
  RescanPolicy p;
  p.after_push = true;
  p.every = 2.0;
  rescans.set_policy(p);
  EXPECT_TRUE(rescans.policy().after_push);
  p.every = -1.0;
  EXPECT_THROW(rescans.set_policy(p), InvalidParameter);
  EXPECT_EQ(rescans.policy().every, 2.0);
  for (int i = 0; i < 10; ++i) stack.session().tick();
  (void)rescans.follow();
  EXPECT_EQ(rescans.replica().scene().spheres.size(), stack.objects().spheres.size());
  std::filesystem::remove(flat);
}

}  // namespace
}  // namespace telenano::runtime
