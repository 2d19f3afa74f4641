// SimulatedAfm with objects attached: the tip pushes a sphere (break-away at
// the statics' threshold, then the sphere follows the tip), stick-slip with
// a kinetic threshold below the static one, the tip force includes the
// object, the tick allocates nothing (a rod breaking too), and detaching
// gives back the slave without objects bit for bit.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "quiet_afm.hpp"
#include "telenano/core/alloc_guard.hpp"
#include "telenano/objects/object_world.hpp"
#include "telenano/slave/simulated_afm.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::slave {
namespace {

surface::HeightMap push_flat() { return surface::make_height_map(128, 128, 2e-6, 2e-6); }

constexpr double kPushR = 25e-9, kTipR = 30e-9, kClearance = 2e-9;

// No noise, drift, hysteresis, creep or tip-surface friction; one substep per
// step; the tip's side 1 nm from a 25 nm sphere at (1, 1) um, its apex 2 nm
// above the flat (free of it).
SimulatedAfmParameters push_quiet() {
  SimulatedAfmParameters p = test::quiet_afm_parameters();
  p.interaction.friction_coefficient = 0.0;
  p.substeps = 1;
  const double dz = kTipR + kClearance - kPushR;
  const double dx = std::sqrt((kPushR + kTipR + 1e-9) * (kPushR + kTipR + 1e-9) - dz * dz);
  p.stage.coarse.position = Vec3(1e-6 - dx, 1e-6, kClearance);
  return p;
}

objects::Scene gold_sphere_scene(const surface::HeightMap& map) {
  objects::Scene s;
  objects::Sphere o;
  o.centre_S = Vec3(1e-6, 1e-6, 0.0);
  o.radius = kPushR;
  o.material = "gold";
  s.spheres.push_back(o);
  objects::rest_on(s, map, "test");
  return s;
}

struct PushRun {
  std::vector<double> fx;      // lateral tip force along x per step [N]
  std::vector<double> x;       // sphere centre x per step [m]
  double breakaway_force = 0;  // |f_T.x| at the first push that moved the sphere along +x [N]
  double predicted = 0;        // the statics' threshold for that contact's geometry [N]
  double travel_after = 0;     // commanded travel after the break-away [m]
  double moved_after = 0;      // sphere travel after it [m]
  std::uint64_t slips = 0;
  std::size_t allocations = 0;
  // Steps the tip touched the sphere, those of them the reading's contact
  // flag missed, and the steps the flag was set.
  int object_contact_steps = 0, flag_missed_steps = 0, flag_steps = 0;
  // Over the second half of the run: the fraction of steps the friction on
  // the tip was at its limit mu_t f_n, its mean magnitude and mean z part
  // [N], and the mean tip-sphere normal force [N].
  double at_limit_fraction = 0.0;
  double friction = 0.0, friction_z = 0.0, normal_force = 0.0;
};

// Drives the tip 25 nm along +x at 0.2 um/s in 1 us steps.
PushRun run_push(double kinetic_fraction, bool with_objects) {
  const surface::HeightMap map = push_flat();
  objects::ObjectWorldParameters wp;
  wp.kinetic_fraction = kinetic_fraction;
  objects::ObjectWorld world(gold_sphere_scene(map), map, wp);
  SimulatedAfm afm(push_quiet(), map);
  if (with_objects) afm.attach_objects(&world);
  control::StageCommand cmd;
  cmd.hold = false;
  cmd.p_ST_ref = afm.reading().p_ST;
  const double dt = 1e-6, v = 0.2e-6;
  const int steps = 125000;
  PushRun r;
  r.fx.reserve(steps);
  r.x.reserve(steps);
  int broke_at = -1;
  double x_break = 0.0;
  {
    AllocationGuard guard;
    for (int i = 0; i < steps; ++i) {
      cmd.p_ST_ref.x() += v * dt;
      afm.command(cmd);
      afm.step(dt);
      const SimulatedAfmTruth t = afm.truth();
      r.fx.push_back(t.tip->f_T_S.x());
      r.x.push_back(world.object(0).end0_S.x());
      const bool touching = with_objects && t.object_contact->contact.md.attached;
      r.object_contact_steps += touching ? 1 : 0;
      r.flag_missed_steps += touching && !afm.reading().in_contact ? 1 : 0;
      r.flag_steps += afm.reading().in_contact ? 1 : 0;
      if (with_objects && i >= steps / 2) {
        const ObjectTipContact& c = *t.object_contact;
        r.at_limit_fraction += c.friction_S.norm() >= 0.97 * 0.3 * c.contact.normal_force ? 1.0 : 0.0;
        r.friction += c.friction_S.norm();
        r.friction_z += c.friction_S.z();
        r.normal_force += c.contact.normal_force;
      }
      if (with_objects && broke_at < 0 && world.last_push().moved > 0.0 && t.object_contact->force_S.x() < 0.0) {
        broke_at = i;
        x_break = world.object(0).end0_S.x();
        r.breakaway_force = std::abs(t.tip->f_T_S.x());
        // A.1 for this geometry: F_x h = xi (N_s0 + F_z) + mu_t N_t R with the
        // push along n: F_z = F_x n_z / |n_x|, N_t = F_x / |n_x|, h = R (1 + n_z).
        const Vec3 n = t.object_contact->geometry.normal_S;
        const objects::ObjectState& o = world.object(0);
        const double nx = std::abs(n.x()), h = kPushR * (1.0 + n.z()), xi = 0.0085 * kPushR;
        r.predicted = xi * (o.weight + o.adhesion) / (h - xi * n.z() / nx - 0.3 * kPushR / nx);
      }
    }
    r.allocations = guard.count();
  }
  if (broke_at >= 0) {
    r.travel_after = v * dt * (steps - 1 - broke_at);
    r.moved_after = world.object(0).end0_S.x() - x_break;
  }
  r.slips = world.object(0).slip_events;
  const double half = static_cast<double>(steps - steps / 2);
  r.at_limit_fraction /= half;
  r.friction /= half;
  r.friction_z /= half;
  r.normal_force /= half;
  return r;
}

// The tip breaks the sphere away at the statics' rolling threshold and then
// rolls it along: >= 90 % of the rest of the travel. No allocation.
TEST(SimulatedAfmObjects, TipBreaksTheSphereAwayAtTheThresholdThenPushesIt) {
  ASSERT_TRUE(alloc_hook_installed());
  const PushRun r = run_push(1.0, true);
  ASSERT_GT(r.predicted, 0.0);
  EXPECT_NEAR(r.breakaway_force, r.predicted, 0.1 * r.predicted);
  ASSERT_GT(r.travel_after, 10e-9);
  EXPECT_GE(r.moved_after, 0.9 * r.travel_after);
  EXPECT_EQ(r.allocations, 0u);
  EXPECT_LE(r.slips, 3u);  // one continuous push (the jump-in may add one)
  // The rolling sphere turns its surface up under the tip, which slips on it
  // at mu_t f_n: the friction on the tip points up (notes A.1's mu_t term).
  EXPECT_GT(r.at_limit_fraction, 0.9);
  EXPECT_NEAR(r.friction, 0.3 * r.normal_force, 0.03 * 0.3 * r.normal_force);
  EXPECT_GT(r.friction_z, 0.9 * r.friction);
}

// The tip force includes the object's: without objects the tip, 2 nm above
// the flat, feels nothing along x.
TEST(SimulatedAfmObjects, TipForceIncludesTheObject) {
  const PushRun with = run_push(1.0, true), without = run_push(1.0, false);
  const double peak_with =
      *std::max_element(with.fx.begin(), with.fx.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  EXPECT_GT(std::abs(peak_with), 0.5 * with.predicted);
  for (const double f : without.fx) ASSERT_EQ(f, 0.0);
}

// The reading's contact flag (the force filter's contact state) is set while
// the tip touches the sphere, 2 nm above the flat; without the sphere never.
TEST(SimulatedAfmObjects, TheContactFlagCoversTheObject) {
  const PushRun with = run_push(1.0, true), without = run_push(1.0, false);
  EXPECT_GT(with.object_contact_steps, 100000);
  EXPECT_EQ(with.flag_missed_steps, 0);
  EXPECT_EQ(without.flag_steps, 0);
}

// Static > kinetic with the cantilever's stiffness: the sphere sticks and
// slips, the tip's lateral force saws between the two thresholds.
TEST(SimulatedAfmObjects, StickSlipWhenKineticIsBelowStatic) {
  const PushRun smooth = run_push(1.0, true), stick = run_push(0.5, true);
  EXPECT_GE(stick.slips, 10u);
  EXPECT_GT(stick.slips, 5 * smooth.slips);
  // After the break-away the force drops towards half the threshold and rises back.
  const std::size_t tail = stick.fx.size() / 2;
  double lo = 1.0, hi = 0.0;
  for (std::size_t i = tail; i < stick.fx.size(); ++i) {
    lo = std::min(lo, std::abs(stick.fx[i]));
    hi = std::max(hi, std::abs(stick.fx[i]));
  }
  EXPECT_LT(lo, 0.75 * stick.predicted);
  EXPECT_GT(hi, 0.9 * stick.predicted);
  EXPECT_GE(stick.moved_after, 0.8 * stick.travel_after);
  EXPECT_EQ(stick.allocations, 0u);
}

// Attaching objects and detaching them leaves the slave as it was, bit for bit.
TEST(SimulatedAfmObjects, DetachedSlaveIsTheSlaveWithoutObjects) {
  const surface::HeightMap map = push_flat();
  objects::ObjectWorld world(gold_sphere_scene(map), map, objects::ObjectWorldParameters{});
  SimulatedAfmParameters p = push_quiet();
  p.stage.coarse.position = Vec3(0.5e-6, 0.5e-6, 3e-9);
  SimulatedAfm plain(p, map), detached(p, map);
  detached.attach_objects(&world);
  detached.attach_objects(nullptr);
  EXPECT_EQ(detached.truth().objects, nullptr);
  control::StageCommand cmd;
  cmd.hold = false;
  cmd.p_ST_ref = plain.reading().p_ST;
  for (int i = 0; i < 3000; ++i) {
    cmd.p_ST_ref += Vec3(1e-12, 0.0, -2e-12);
    plain.command(cmd);
    detached.command(cmd);
    plain.step(1e-5);
    detached.step(1e-5);
    ASSERT_EQ(plain.truth().tip->f_T_S, detached.truth().tip->f_T_S) << i;
    ASSERT_EQ(plain.reading().bridge_voltage, detached.reading().bridge_voltage) << i;
  }
  EXPECT_TRUE(plain.truth().tip->md.attached);
}

TEST(SimulatedAfmObjects, RefusesAWorldForAnotherTip) {
  const surface::HeightMap map = push_flat();
  objects::ObjectWorldParameters wp;
  wp.tip_radius = 20e-9;
  objects::ObjectWorld world(gold_sphere_scene(map), map, wp);
  SimulatedAfm afm(push_quiet(), map);
  EXPECT_THROW(afm.attach_objects(&world), InvalidParameter);
  SimulatedAfmParameters dyn = push_quiet();
  dyn.cantilever_mode.enabled = true;
  SimulatedAfm with_mode(dyn, map);
  objects::ObjectWorld ok(gold_sphere_scene(map), map, objects::ObjectWorldParameters{});
  EXPECT_THROW(with_mode.attach_objects(&ok), InvalidParameter);
}

// A thin 1.5 um tube across the path, pushed at mid-length by the tip pressed
// on the substrate: past eps_f = 6.3 % (P ~ 8 nN, far below its sliding
// threshold f L) it breaks in two during the tick, which allocates nothing.
// A 1.5 um tube pushed across its middle until it breaks, the stage
// stepping `step` [m] per microsecond; `segment` is
// ObjectWorldParameters::rod_segment_length. Returns the world's rod objects
// after, and the peak strain on the way; asserts the loop allocated nothing.
struct BreakRun {
  std::size_t objects = 0;
  std::uint64_t breaks = 0;
  std::uint64_t relaxations = 0;
  double peak = 0.0;
};

BreakRun break_during_run(double segment, double step) {
  const surface::HeightMap map = push_flat();
  objects::Scene s;
  objects::Rod rod;
  rod.end0_S = Vec3(1e-6, 0.25e-6, 0.0);
  rod.end1_S = Vec3(1e-6, 1.75e-6, 0.0);
  rod.radius = 5e-9;
  rod.material = "cnt";
  s.rods.push_back(rod);
  objects::rest_on(s, map, "test");
  objects::ObjectWorldParameters wp;
  wp.rod_segment_length = segment;
  objects::ObjectWorld world(s, map, wp);
  SimulatedAfmParameters p = push_quiet();
  p.stage.coarse.position = Vec3(1e-6 - 40e-9, 1e-6, 2e-9);
  SimulatedAfm afm(p, map);
  afm.attach_objects(&world);
  control::StageCommand cmd;
  cmd.hold = false;
  cmd.p_ST_ref = afm.reading().p_ST;
  // Press 3 nm into the flat, then push along +x.
  for (int i = 0; i < 5000; ++i) {
    cmd.p_ST_ref.z() -= 1e-12;
    afm.command(cmd);
    afm.step(1e-6);
  }
  EXPECT_TRUE(afm.truth().tip->md.attached);
  EXPECT_TRUE(alloc_hook_installed());
  AllocationGuard guard;
  double peak = 0.0;
  for (int i = 0; i < 100000 && world.counters().breaks == 0; ++i) {
    cmd.p_ST_ref.x() += step;
    afm.command(cmd);
    afm.step(1e-6);
    for (const objects::ObjectState& o : world.objects()) peak = std::max(peak, o.peak_strain);
  }
  for (int i = 0; i < 1000; ++i) {
    cmd.p_ST_ref.x() += 0.2e-12;
    afm.command(cmd);
    afm.step(1e-6);
  }
  EXPECT_EQ(guard.count(), 0u);
  return BreakRun{world.size(), world.counters().breaks, world.counters().chain_relaxations, peak};
}

TEST(SimulatedAfmObjects, RodBreaksDuringTheRunWithoutAllocating) {
  // A rigid capsule: it breaks in two, a new piece from the capacity reserved at setup.
  const BreakRun r = break_during_run(0.0, 0.2e-12);
  EXPECT_EQ(r.objects, 2u);
  EXPECT_EQ(r.breaks, 1u);
  EXPECT_GT(r.peak, 0.063);
  EXPECT_LT(r.peak, 0.07);  // broke as it passed the breaking strain
}

TEST(SimulatedAfmObjects, ABendingChainPushedThroughTheRunAllocatesNothing) {
  // Twelve elastic segments (1.5 um / 50 nm, at most 12), pushed 200 nm
  // across its middle: the chain solves run in the substeps, the tube bends
  // and slides, and nothing is allocated (breaking only unlinks a joint).
  const BreakRun r = break_during_run(50e-9, 2e-12);
  EXPECT_EQ(r.objects, 12u);
  EXPECT_GT(r.peak, 1e-3) << "it bent";
  EXPECT_GT(r.relaxations, 1000u) << "the chain was solved in the loop";
}

}  // namespace
}  // namespace telenano::slave
