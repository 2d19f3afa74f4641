#include "telenano/slave/simulated_afm.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <gtest/gtest.h>

#include "quiet_afm.hpp"
#include "telenano/core/alloc_guard.hpp"
#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::slave {
namespace {

surface::HeightMap flat() { return surface::make_height_map(64, 64, 1e-6, 1e-6); }

// Quiet instrument: no noise, drift, hysteresis or creep, tip 5 nm above a flat.
SimulatedAfmParameters quiet() {
  SimulatedAfmParameters p = test::quiet_afm_parameters();
  p.stage.coarse.position = Vec3(0.5e-6, 0.5e-6, 5e-9);
  p.interaction.friction_coefficient = 0.0;
  return p;
}

control::StageCommand at(const Vec3& p) {
  control::StageCommand c;
  c.p_ST_ref = p;
  c.hold = false;
  return c;
}

}  // namespace

TEST(SimulatedAfm, RefusesBadSetupNamingTheParameter) {
  const surface::HeightMap map = flat();
  auto name_of = [&](SimulatedAfmParameters p) -> std::string {
    try {
      SimulatedAfm afm(p, map);
    } catch (const InvalidParameter& e) {
      return e.parameter();
    }
    return "accepted";
  };
  SimulatedAfmParameters p;
  p.cantilever.kz = -8.0;
  EXPECT_EQ(name_of(p), "kz");
  p = SimulatedAfmParameters{};
  p.stage.axes[2].travel_max = p.stage.axes[2].travel_min;
  EXPECT_EQ(name_of(p), "stage.z.travel_max");
  p = SimulatedAfmParameters{};
  p.stage.axes[0].damping_ratio = -0.1;
  EXPECT_EQ(name_of(p), "stage.x.damping_ratio");
  p = SimulatedAfmParameters{};
  p.substeps = 0;
  EXPECT_EQ(name_of(p), "substeps");
  p = SimulatedAfmParameters{};
  p.gains.kp.z() = -1.0;
  EXPECT_EQ(name_of(p), "gains.kp.z");
  EXPECT_EQ(name_of(SimulatedAfmParameters{}), "accepted");
}

// The default is the paper's case; Fz_max from eq. 3 with Sy = 7 GPa.
TEST(SimulatedAfm, DefaultsAreThePapersSiliconCase) {
  const surface::HeightMap map = flat();
  const SimulatedAfm afm(SimulatedAfmParameters{}, map);
  EXPECT_DOUBLE_EQ(afm.cantilever().kz(), 8.0);
  EXPECT_NEAR(afm.cantilever().dtheta_per_fz(), -0.1198e-9 / 1e-9, 0.0005);
  EXPECT_DOUBLE_EQ(afm.sensor().parameters().sensitivity, 34.4e-9);
  EXPECT_NEAR(afm.interaction().contact().pull_off_force(), -80.6e-9, 0.5e-9);
  EXPECT_NEAR(afm.status().max_force, 50e-6 * 9e-12 * 7e9 / (6 * 155e-6), 1e-9);
}

// Approach-retract through the whole instrument (stage servo, substeps,
// sensing: the reading is the mean over a tick) at 0.1, 1 and 10 um/s: jump-in when the undeflected gap reaches
// h0 (sampled once a 0.1 ms tick: within the base's motion in one tick), and
// the largest attraction felt before pull-off within 1 % of the
// cantilever-instability prediction (-80.64 nN, see tip_interaction_test)
// plus what the force can change in one tick near the fold.
TEST(SimulatedAfm, ApproachRetractAtSeveralSpeeds) {
  const surface::HeightMap map = flat();
  for (double speed : {1e-7, 1e-6, 1e-5}) {
    SimulatedAfm afm(quiet(), map);
    const double h0 = afm.interaction().contact().jump_in_separation();
    const double dt = 1e-4;
    const Vec3 start = afm.reading().p_ST;
    double z = start.z(), jump_in_base = 1.0, min_force = 0.0, min_est = 0.0;
    bool was = false;
    int phase = 0, jumps_off = 0;
    for (int i = 0; i < 2000000 && phase < 2; ++i) {
      z += (phase == 0 ? -speed : speed) * dt;
      if (phase == 0 && z < -5e-9) phase = 1;
      afm.command(at(Vec3(start.x(), start.y(), z)));
      afm.step(dt);
      const auto tr = afm.truth();
      if (!was && tr.tip->md.attached && jump_in_base > 0.5) jump_in_base = tr.p_base_S.z();
      if (was && !tr.tip->md.attached) {
        ++jumps_off;
        phase = 2;
      }
      was = tr.tip->md.attached;
      min_force = std::min(min_force, tr.tip->normal_force);
      min_est = std::min(min_est, afm.reading().f_T_S.z());
    }
    std::printf("speed %.0e m/s: jump-in at base gap %.4f nm (h0 %.4f), min force %.3f nN (estimated %.3f)\n", speed,
                jump_in_base * 1e9, h0 * 1e9, min_force * 1e9, min_est * 1e9);
    EXPECT_EQ(jumps_off, 1);
    // Sampled once a tick: the base moves speed * dt between samples, and
    // near the fold the force changes by up to 1/c_zz (8.71 N/m) times that.
    const double tick_motion = speed * dt, tick_force = 8.71 * tick_motion;
    EXPECT_LE(jump_in_base, h0 + 2e-12);
    EXPECT_GE(jump_in_base, h0 - tick_motion - 2e-12);
    EXPECT_LE(min_force, -80.64e-9 * 0.99 + tick_force);
    EXPECT_GE(min_force, -80.64e-9 * 1.01);
    // Through bridge, ADC and eq. 2, and the reading is the tick's mean: not
    // below the least force, and within what the force changes over the tick
    // before the fold and over that tick itself of it.
    EXPECT_GE(min_est, min_force - 0.002 * 80.64e-9);
    EXPECT_LE(min_est, min_force + 0.002 * 80.64e-9 + 2.0 * tick_force);
    EXPECT_TRUE(afm.status().ok());
  }
}

// The first flexural mode (f0 = 171.8 kHz, Q = 300) at a slow approach-retract
// (1 um/s, h = T0/20.4), against the quasi-static cantilever at the same
// substeps: the free tip is at rest before contact, so it jumps in where the
// quasi-static one does (base gap h0, the same tick); past the cantilever's
// instability the tip leaves within a fraction of a mode period (<< the tick)
// along the same MD curve, whose lowest force is the rigid pull-off P_c: the
// tick-sampled attraction lies between P_c and the quasi-static one plus what
// one tick's motion changes (8.71 N/m x speed x dt), and the jump-off comes
// within one tick's base motion. No allocation; the resolution flag stays off.
TEST(SimulatedAfm, FlexuralModeJumpsWhereTheQuasiStaticCantileverDoes) {
  const surface::HeightMap map = flat();
  const double speed = 1e-6, dt = 1e-5;
  struct Run {
    double jump_in_base = 1.0, jump_off_base = 1.0, min_force = 0.0;
    std::uint32_t flags = 0;
  };
  auto run = [&](bool dynamic) {
    SimulatedAfmParameters p = quiet();
    p.cantilever_mode.enabled = dynamic;
    p.substeps = 35;
    SimulatedAfm afm(p, map);
    const Vec3 start = afm.reading().p_ST;
    Run r;
    double z = start.z();
    bool was = false;
    int phase = 0;
    AllocationGuard guard;
    for (int i = 0; i < 100000 && phase < 2; ++i) {
      z += (phase == 0 ? -speed : speed) * dt;
      if (phase == 0 && z < -5e-9) phase = 1;
      afm.command(at(Vec3(start.x(), start.y(), z)));
      r.flags |= afm.step(dt).flags;
      const auto tr = afm.truth();
      if (!was && tr.tip->md.attached && r.jump_in_base > 0.5) r.jump_in_base = tr.p_base_S.z();
      if (was && !tr.tip->md.attached) {
        r.jump_off_base = tr.p_base_S.z();
        phase = 2;
      }
      was = tr.tip->md.attached;
      r.min_force = std::min(r.min_force, tr.tip->normal_force);
    }
    EXPECT_EQ(guard.count(), 0u);
    EXPECT_EQ(phase, 2);
    return r;
  };
  ASSERT_TRUE(alloc_hook_installed());
  const Run qs = run(false), dyn = run(true);
  const SimulatedAfm ref(quiet(), map);
  const double h0 = ref.interaction().contact().jump_in_separation();
  const double p_c = ref.interaction().contact().pull_off_force();
  std::printf("quasi-static: in %.5f nm, off %.5f nm, min %.4f nN; mode: in %.5f nm, off %.5f nm, min %.4f nN\n",
              qs.jump_in_base * 1e9, qs.jump_off_base * 1e9, qs.min_force * 1e9, dyn.jump_in_base * 1e9,
              dyn.jump_off_base * 1e9, dyn.min_force * 1e9);
  const double tick_motion = speed * dt, tick_force = 8.71 * tick_motion;
  EXPECT_NEAR(dyn.jump_in_base, qs.jump_in_base, 1e-15);
  EXPECT_LE(dyn.jump_in_base, h0 + 2e-12);
  EXPECT_GE(dyn.min_force, p_c - 1e-13);
  EXPECT_LE(dyn.min_force, qs.min_force + tick_force);
  EXPECT_NEAR(dyn.jump_off_base, qs.jump_off_base, tick_motion + 1e-15);
  EXPECT_FALSE(dyn.flags & status_flags::kModeUnresolved);
  EXPECT_FALSE(qs.flags & status_flags::kModeUnresolved);
}

// Substeps coarser than T0/20 are flagged and counted, not refused (dt is
// only known at step()); the step stays stable and finite.
TEST(SimulatedAfm, CoarseSubstepsFlagTheUnresolvedMode) {
  const surface::HeightMap map = flat();
  SimulatedAfmParameters p = quiet();
  p.cantilever_mode.enabled = true;
  p.stage.coarse.position = Vec3(0.5e-6, 0.5e-6, 0.0);  // in contact
  SimulatedAfm afm(p, map);
  ASSERT_NE(afm.mode(), nullptr);
  const double T0 = 1.0 / *afm.cantilever().resonance_frequency();
  EXPECT_FALSE(afm.step(10.0 * T0 / 20.0).flags & status_flags::kModeUnresolved);
  for (int i = 0; i < 1000; ++i) {
    const SlaveStatus& st = afm.step(1e-4);  // 10 us substeps: 1.7 T0
    ASSERT_TRUE(st.flags & status_flags::kModeUnresolved);
    ASSERT_TRUE(std::isfinite(afm.truth().mode->deflection));
  }
  EXPECT_EQ(afm.status().warnings.unresolved_mode_steps, 1000u);
  EXPECT_TRUE(afm.truth().tip->md.attached);
  // At rest in contact the mode sits in the quasi-static equilibrium.
  EXPECT_NEAR(afm.truth().mode->deflection, afm.interaction().beam_normal().dot(afm.truth().tip->p_BT_S), 1e-15);
  EXPECT_NEAR(afm.truth().mode->deflection, afm.interaction().normal_deflection(afm.truth().tip->f_T_S), 1e-12);
}

// Past Fz_max the probe is reported broken, the reading turns invalid and the
// stage stops moving towards the sample; a warning comes first.
TEST(SimulatedAfm, ExceedingFzMaxIsReportedAndBlocksApproach) {
  const surface::HeightMap map = flat();
  SimulatedAfmParameters p = quiet();
  p.protection.max_force = 100e-9;
  SimulatedAfm afm(p, map);
  const Vec3 start = afm.reading().p_ST;
  bool warned = false;
  double z = start.z(), z_at_fault = 0.0;
  for (int i = 0; i < 4000; ++i) {
    z -= 1e-11;
    afm.command(at(Vec3(start.x(), start.y(), z)));
    const SlaveStatus& st = afm.step(1e-4);
    if (st.flags & status_flags::kForceWarning) warned = true;
    if (!st.ok() && z_at_fault == 0.0) z_at_fault = afm.truth().p_base_S.z();
  }
  EXPECT_TRUE(warned);
  EXPECT_EQ(afm.status().fault, SlaveFault::kProbeBroken);
  EXPECT_TRUE(afm.status().flags & status_flags::kProbeBroken);
  EXPECT_GT(afm.status().warnings.blocked_motions, 0u);
  control::SlaveSensed sensed;
  afm.read(sensed);
  EXPECT_FALSE(sensed.valid);
  // Commanded 40 nm down, held where the fault latched (within the servo's settling).
  EXPECT_NEAR(afm.truth().p_base_S.z(), z_at_fault, 0.2e-9);
  EXPECT_LT(afm.truth().tip->normal_force, 1.3 * 100e-9);
  afm.clear_fault();
  EXPECT_TRUE(afm.status().ok());
}

// NaN commands never reach the stage: held at the last valid command and
// counted; the run is then identical to one without them. Deterministic by seed.
TEST(SimulatedAfm, NonFiniteCommandsAreHeldAndRunsAreDeterministic) {
  const surface::HeightMap map = flat();
  SimulatedAfmParameters p;  // full noise, drift, hysteresis, creep
  p.stage.coarse.position = Vec3(0.5e-6, 0.5e-6, 3e-9);
  SimulatedAfm a(p, map), b(p, map);
  p.seed = 2;
  SimulatedAfm c(p, map);
  const Vec3 start = a.reading().p_ST;
  for (int i = 0; i < 300; ++i) {
    const auto cmd = at(start + Vec3(0, 0, -1e-11 * i));
    a.command(cmd);
    b.command(cmd);
    c.command(cmd);
    if (i % 7 == 0) {
      auto bad = cmd;
      bad.p_ST_ref.z() = std::nan("");
      b.command(bad);
      auto inf = cmd;
      inf.u_S.x() = INFINITY;
      b.command(inf);
    }
    a.step(1e-4);
    b.step(1e-4);
    c.step(1e-4);
    ASSERT_EQ(a.reading().bridge_voltage, b.reading().bridge_voltage) << i;
    ASSERT_EQ(a.reading().p_ST, b.reading().p_ST) << i;
  }
  EXPECT_EQ(b.status().warnings.rejected_commands, 2u * 43u);
  EXPECT_EQ(a.status().warnings.rejected_commands, 0u);
  EXPECT_NE(a.reading().bridge_voltage, c.reading().bridge_voltage);
  EXPECT_TRUE(std::isfinite(b.truth().p_base_S.z()));
  // A bad time step does nothing and is reported.
  const double t = a.reading().t;
  EXPECT_TRUE(a.step(-1.0).flags & status_flags::kBadTimeStep);
  EXPECT_EQ(a.reading().t, t);
}

// The coarse stage moves at its speed to its (clamped) target, and the fine
// stage, servoing the same absolute setpoint, keeps the tip where it was.
TEST(SimulatedAfm, TheCoarseStageTravelsAtItsSpeedWhileTheFineStageHoldsTheTip) {
  const surface::HeightMap map = flat();
  SimulatedAfmParameters p = quiet();
  p.stage.coarse.position.z() = 50e-9;  // well clear of the surface
  SimulatedAfm afm(p, map);
  for (int i = 0; i < 50; ++i) afm.step(1e-4);  // settle
  const Vec3 tip = afm.reading().p_ST;
  const Vec3 coarse0 = afm.truth().stage->coarse;
  const Vec3 fine0 = afm.stage().fine_position(*afm.truth().stage);
  afm.move_coarse(coarse0 + Vec3(2e-6, 0.0, 0.0));
  const double speed = p.stage.coarse.speed;  // 1e-4 m/s: 2 um in 20 ms
  double worst = 0.0;
  for (int i = 0; i < 100; ++i) {  // 10 ms
    afm.command(at(tip));
    afm.step(1e-4);
    worst = std::max(worst, (afm.reading().p_ST - tip).norm());
  }
  EXPECT_NEAR(afm.truth().stage->coarse.x() - coarse0.x(), speed * 10e-3, 1e-9);
  EXPECT_EQ(afm.truth().stage->coarse.y(), coarse0.y());
  for (int i = 0; i < 200; ++i) {  // 20 ms more: arrived
    afm.command(at(tip));
    afm.step(1e-4);
    worst = std::max(worst, (afm.reading().p_ST - tip).norm());
  }
  EXPECT_NEAR(afm.truth().stage->coarse.x() - coarse0.x(), 2e-6, 1e-12);
  // The fine stage absorbed the 2 um.
  const Vec3 fine = afm.stage().fine_position(*afm.truth().stage);
  EXPECT_NEAR(fine.x() - fine0.x(), -2e-6, 1e-9) << "fine stage " << fine.transpose();
  // While the coarse stage ramps, the servo lags by about v 2 zeta / omega
  // (100 um/s over a ~3 kHz closed loop: ~8 nm); at rest it is back on the spot.
  EXPECT_LT(worst, 12e-9) << "tip moved by " << worst << " m";
  EXPECT_GT(worst, 0.5e-9) << "the fine stage cannot follow a ramp without lag";
  EXPECT_LT((afm.reading().p_ST - tip).norm(), 0.1e-9);
  // A target beyond its range is clamped to it; a NaN one is refused and counted.
  afm.move_coarse(Vec3(1.0, 0.0, 0.0));
  EXPECT_EQ(afm.truth().stage->coarse_target.x(), p.stage.coarse.travel_max.x());
  const Vec3 before = afm.truth().stage->coarse_target;
  const std::uint64_t rejected = afm.status().warnings.rejected_commands;
  afm.move_coarse(Vec3(std::nan(""), 0.0, 0.0));
  EXPECT_EQ(afm.truth().stage->coarse_target, before);
  EXPECT_EQ(afm.status().warnings.rejected_commands, rejected + 1);
}

// Travel clamp and rate limit on the setpoint; the decoupled mode holds x.
TEST(SimulatedAfm, SetpointsAreClampedRateLimitedAndDecoupled) {
  const surface::HeightMap map = flat();
  SimulatedAfmParameters p = quiet();
  p.stage.coarse.position = Vec3(0.5e-6, 0.5e-6, 1e-6);
  p.decoupled_motion = true;
  p.estimation = ForceEstimation::kDecoupled;
  SimulatedAfm afm(p, map);
  afm.command(at(Vec3(3e-6, 0.5e-6 + 50e-6, 1e-6)));
  const SlaveStatus& st = afm.step(1e-4);
  EXPECT_TRUE(st.flags & status_flags::kStageLimit);
  EXPECT_TRUE(st.flags & status_flags::kRateLimited);
  for (int i = 0; i < 300; ++i) afm.step(1e-4);                  // 30 ms at 1 mm/s: 30 um > travel
  EXPECT_NEAR(afm.reading().p_ST.y(), 0.5e-6 + 10e-6, 0.05e-9);  // at the end of the +-10 um travel
  EXPECT_NEAR(afm.reading().p_ST.x(), 0.5e-6, 0.05e-9);          // x held
}

// Far from the surface the deflection noise is the thermal kB T / kz inside
// the reading's bandwidth, 1 / (2 dt) = 5 kHz: the fraction 2 B / (pi f0 Q)
// of it for the beam's 171.8 kHz and Q = 300 (force_sensor.hpp), within 5
// standard errors; the step allocates nothing.
TEST(SimulatedAfm, NoiseStatisticsAndNoAllocation) {
  const surface::HeightMap map = flat();
  SimulatedAfmParameters p;
  p.stage.coarse.position = Vec3(0.5e-6, 0.5e-6, 1e-6);
  p.sensor.electronic_noise = 0.0;
  p.sensor.adc_bits = 31;
  SimulatedAfm afm(p, map);
  constexpr int n = 50000;
  double sum = 0.0, sum2 = 0.0;
  ASSERT_TRUE(alloc_hook_installed());
  {
    AllocationGuard guard;
    for (int i = 0; i < n; ++i) {
      afm.command(at(afm.reading().p_ST));
      afm.step(1e-4);
      const double d = afm.reading().deflection;
      sum += d;
      sum2 += d * d;
    }
    EXPECT_EQ(guard.count(), 0u);
  }
  const double f0 = *afm.cantilever().resonance_frequency();
  EXPECT_NEAR(f0, 171.8e3, 0.1e3);
  const double band = 2.0 * 5e3 / (kPi * f0 * 300.0);
  const double var = sum2 / n - (sum / n) * (sum / n), expect = 1.380649e-23 * 298.15 / 8.0 * band;
  EXPECT_NEAR(var, expect, 5.0 * std::sqrt(2.0 / n) * expect);
}

// The slave follows a deformed working copy: swapping the map changes the force.
TEST(SimulatedAfm, ForceFollowsASwappedSurface) {
  const surface::HeightMap a = flat();
  surface::HeightMap b = flat();
  for (auto& v : b.data) v = -1e-9f;  // the surface sank by 1 nm (a dent)
  SimulatedAfmParameters p = quiet();
  p.stage.coarse.position = Vec3(0.5e-6, 0.5e-6, 0.0);
  SimulatedAfm afm(p, a);
  for (int i = 0; i < 100; ++i) afm.step(1e-4);
  const double fa = afm.truth().tip->normal_force;
  afm.set_surface(b);
  for (int i = 0; i < 100; ++i) afm.step(1e-4);
  const double fb = afm.truth().tip->normal_force;
  EXPECT_GT(fa, fb + 5e-9);  // 1 nm less indentation: ~8 nN less repulsion
  surface::HeightMap bad = flat();
  bad.xy_unit = "nm";
  EXPECT_THROW(afm.set_surface(bad), InvalidParameter);
}

}  // namespace telenano::slave
