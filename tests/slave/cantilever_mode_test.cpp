#include "telenano/slave/cantilever_mode.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"
#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/slave/simulated_afm.hpp"
#include "telenano/slave/tip_interaction.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::slave {
namespace {

CantileverModeParameters on(double q = 300.0) {
  CantileverModeParameters p;
  p.enabled = true;
  p.q = q;
  return p;
}

// x(t) of m x'' + b x' + k x = F (F constant) from x0, v0: the closed form
// of the damped oscillator, written out per damping regime.
struct Exact {
  double x, v;
};
Exact oscillator(double k, double m, double b, double F, double x0, double v0, double t) {
  const double w = std::sqrt(k / m), a = b / (2.0 * m), xs = F / k, y0 = x0 - xs;
  double x = 0.0, v = 0.0;
  if (std::abs(a - w) < 1e-9 * w) {  // critical
    const double c = v0 + a * y0, e = std::exp(-a * t);
    x = (y0 + c * t) * e;
    v = (c - a * (y0 + c * t)) * e;
  } else if (a < w) {
    const double wd = std::sqrt(w * w - a * a);
    const double A = y0, B = (v0 + a * y0) / wd;
    const double e = std::exp(-a * t), c = std::cos(wd * t), s = std::sin(wd * t);
    x = e * (A * c + B * s);
    v = e * (-a * (A * c + B * s) + wd * (-A * s + B * c));
  } else {
    const double r = std::sqrt(a * a - w * w), l1 = -a + r, l2 = -a - r;
    const double c2 = (v0 - l1 * y0) / (l2 - l1), c1 = y0 - c2;
    x = c1 * std::exp(l1 * t) + c2 * std::exp(l2 * t);
    v = c1 * l1 * std::exp(l1 * t) + c2 * l2 * std::exp(l2 * t);
  }
  return {xs + x, v};
}

std::string refused(const CantileverModeParameters& p, const physics::Cantilever& c) {
  try {
    const CantileverMode m(p, c);
  } catch (const InvalidParameter& e) {
    return e.parameter();
  }
  return "accepted";
}

}  // namespace

// m = kz / (2 pi f0)^2, b = sqrt(kz m) / Q, f0 from the beam's own resonance
// (eq. of cantilever.hpp: 171.8 kHz for the paper's beam), Q = 300.
TEST(CantileverMode, DefaultsAndDerivedParameters) {
  const physics::Cantilever beam(paper_cantilever());
  const CantileverMode mode(on(), beam);
  EXPECT_NEAR(mode.resonance(), 171.792e3, 1.0);
  EXPECT_DOUBLE_EQ(mode.resonance(), *beam.resonance_frequency());
  EXPECT_DOUBLE_EQ(mode.quality_factor(), 300.0);
  const double w = 2.0 * kPi * mode.resonance();
  EXPECT_NEAR(mode.mass(), 8.0 / (w * w), 1e-25);
  EXPECT_NEAR(mode.damping(), std::sqrt(8.0 * mode.mass()) / 300.0, 1e-22);
  EXPECT_NEAR(mode.decay_time(), 2.0 * 300.0 / w, 1e-15);  // 0.556 ms
  EXPECT_TRUE(mode.resolves(mode.period() / 20.0));
  EXPECT_FALSE(mode.resolves(mode.period() / 19.0));
  CantileverModeParameters given = on();
  given.f0 = 60e3;
  EXPECT_DOUBLE_EQ(CantileverMode(given, beam).resonance(), 60e3);
  EXPECT_FALSE(SimulatedAfmParameters{}.cantilever_mode.enabled);  // quasi-static by default
}

// Q <= 0, f0 <= 0 and non-finite values are refused naming the field, by the
// model and by the simulated AFM's setup (even with the mode off).
TEST(CantileverMode, RefusesBadParametersNamingThem) {
  const physics::Cantilever beam(paper_cantilever());
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (double q : {0.0, -300.0, nan, inf}) EXPECT_EQ(refused(on(q), beam), "cantilever_mode.q") << q;
  for (double f0 : {0.0, -1e5, nan, inf}) {
    CantileverModeParameters p = on();
    p.f0 = f0;
    EXPECT_EQ(refused(p, beam), "cantilever_mode.f0") << f0;
  }
  physics::CantileverParameters no_density = paper_cantilever();
  no_density.density.reset();
  EXPECT_EQ(refused(on(), physics::Cantilever(no_density)), "cantilever_mode.f0");
  CantileverModeParameters given = on();
  given.f0 = 60e3;
  EXPECT_EQ(refused(given, physics::Cantilever(no_density)), "accepted");

  const surface::HeightMap map = surface::make_height_map(16, 16, 1e-6, 1e-6);
  auto afm_refuses = [&](const SimulatedAfmParameters& p) -> std::string {
    try {
      SimulatedAfm afm(p, map);
    } catch (const InvalidParameter& e) {
      return e.parameter();
    }
    return "accepted";
  };
  SimulatedAfmParameters p;
  p.cantilever_mode = on(0.0);
  EXPECT_EQ(afm_refuses(p), "cantilever_mode.q");
  p.cantilever_mode.enabled = false;
  EXPECT_EQ(afm_refuses(p), "cantilever_mode.q");
  p.cantilever_mode = on(-1.0);
  EXPECT_EQ(afm_refuses(p), "cantilever_mode.q");
  p.cantilever_mode = on();
  p.cantilever_mode.f0 = -1.0;
  EXPECT_EQ(afm_refuses(p), "cantilever_mode.f0");
  p.cantilever_mode.f0 = nan;
  EXPECT_EQ(afm_refuses(p), "cantilever_mode.f0");
  p.cantilever_mode = on();
  EXPECT_EQ(afm_refuses(p), "accepted");
  SimulatedAfm quasi_static(SimulatedAfmParameters{}, map);
  EXPECT_THROW(quasi_static.set_mode_state(1e-9, 0.0), InvalidParameter);
}

// The linear part is integrated exactly: against the closed form at steps
// from T0/50 to 3 T0, under-, critically and over-damped, free and under a
// held force, to round-off (1e-10 of the amplitude over 200 steps).
TEST(CantileverMode, MotionIsExactAtAnyStep) {
  const physics::Cantilever beam(paper_cantilever());
  for (double q : {300.0, 0.5, 0.500001, 0.2}) {
    const CantileverMode mode(on(q), beam);
    for (double steps_per_period : {50.0, 7.3, 1.0 / 3.0}) {
      const double h = mode.period() / steps_per_period;
      for (double F : {0.0, 40e-9}) {
        CantileverModeState s;
        s.deflection = 2e-9;
        s.velocity = 1e-3;
        double worst = 0.0;
        for (int i = 1; i <= 200; ++i) {
          const double free = mode.free_deflection(s, h);
          EXPECT_NEAR(free, s.phi[0] * s.deflection + s.phi[1] * s.velocity, 1e-24);
          mode.advance(s, F);
          const Exact e = oscillator(mode.stiffness(), mode.mass(), mode.damping(), F, 2e-9, 1e-3, i * h);
          worst = std::max(worst, std::abs(s.deflection - e.x));
          EXPECT_NEAR(s.velocity, e.v, 1e-10 * (1e-3 + 2e-9 * 2 * kPi * mode.resonance())) << q << " " << i;
        }
        EXPECT_LT(worst, 1e-10 * 2e-9) << q << " " << steps_per_period << " " << F;
      }
    }
  }
  // Long substeps (>> decay time): a held force gives the static deflection F / kz.
  const CantileverMode mode(on(), beam);
  CantileverModeState s;
  mode.free_deflection(s, 100.0 * mode.decay_time());
  mode.advance(s, 80e-9);
  EXPECT_NEAR(s.deflection, 80e-9 / 8.0, 1e-12 * 1e-8);
  EXPECT_NEAR(s.gamma, 1.0 / 8.0, 1e-15);
}

// A plucked cantilever far from the surface, through the whole simulated AFM
// at h = T0/50: the damped frequency f0 sqrt(1 - 1/(4 Q^2)) from 40 zero
// crossings to 1e-6, and the logarithmic decrement over 30 periods pi/Q
// (exactly 2 pi zeta / sqrt(1 - zeta^2), 1.4e-6 from pi/Q at Q = 300) to 1e-4;
// the bridge reads the ring within one ADC step. No allocation.
TEST(CantileverMode, FreeRingDownHasTheModesFrequencyAndDecay) {
  const surface::HeightMap map = surface::make_height_map(16, 16, 1e-6, 1e-6);
  for (double q : {300.0, 30.0}) {
    SimulatedAfmParameters p;
    for (auto& a : p.stage.axes) {
      a.sensor_noise = 0.0;
      a.drift_rate = 0.0;
    }
    p.stage.coarse.position = Vec3(0.5e-6, 0.5e-6, 1e-6);  // 1 um up: no force
    p.sensor.electronic_noise = 0.0;
    p.sensor.temperature = 0.0;
    p.cantilever_mode = on(q);
    p.substeps = 1;
    SimulatedAfm afm(p, map);
    const CantileverMode& mode = *afm.mode();
    const double h = mode.period() / 50.0;
    afm.set_mode_state(2e-9, 0.0);
    std::vector<double> xi, bridge;
    const int periods = 42;
    xi.reserve(50 * periods + 1);
    bridge.reserve(50 * periods + 1);
    xi.push_back(2e-9);
    bridge.push_back(2e-9);
    ASSERT_TRUE(alloc_hook_installed());
    {
      AllocationGuard guard;
      for (int i = 0; i < 50 * periods; ++i) {
        afm.step(h);
        xi.push_back(afm.truth().mode->deflection);
        bridge.push_back(afm.reading().deflection);
      }
      EXPECT_EQ(guard.count(), 0u);
    }
    EXPECT_FALSE(afm.status().flags & status_flags::kModeUnresolved);
    EXPECT_EQ(afm.truth().tip_counters->jumps_in, 0u);
    const double lsb = afm.sensor().lsb() * p.sensor.sensitivity;
    for (std::size_t i = 0; i < xi.size(); ++i) ASSERT_NEAR(bridge[i], xi[i], lsb) << i;
    // Zero crossings (linear interpolation: the curvature there is ~zeta, tiny).
    std::vector<double> crossings;
    for (std::size_t i = 1; i < xi.size(); ++i)
      if ((xi[i - 1] > 0.0) != (xi[i] > 0.0))
        crossings.push_back(h * (static_cast<double>(i - 1) + xi[i - 1] / (xi[i - 1] - xi[i])));
    ASSERT_GE(crossings.size(), 81u);
    const double zeta = 0.5 / q;
    const double fd = mode.resonance() * std::sqrt(1.0 - zeta * zeta);
    const double f_measured = 40.0 / (crossings[80] - crossings[0]);
    EXPECT_NEAR(f_measured / fd, 1.0, 1e-6) << q;
    // Maxima, each refined by the parabola through its three samples.
    std::vector<double> peaks;
    for (std::size_t i = 1; i + 1 < xi.size(); ++i)
      if (xi[i] > xi[i - 1] && xi[i] >= xi[i + 1]) {
        const double a = xi[i - 1], b = xi[i], c = xi[i + 1];
        peaks.push_back(b + 0.125 * (a - c) * (a - c) / (2.0 * b - a - c));
      }
    ASSERT_GE(peaks.size(), 31u);
    const double decrement = std::log(peaks[0] / peaks[30]) / 30.0;
    std::printf("Q %.0f: f %.3f Hz (theory %.3f), log decrement %.6f (pi/Q %.6f)\n", q, f_measured, fd, decrement,
                kPi / q);
    EXPECT_NEAR(decrement / (2.0 * kPi * zeta / std::sqrt(1.0 - zeta * zeta)), 1.0, 1e-4) << q;
    EXPECT_NEAR(decrement / (kPi / q), 1.0, 1e-4 + 1.0 / (8.0 * q * q)) << q;
  }
}

// With substeps much longer than the decay time the mode is at rest in its
// static equilibrium at every substep: the coupling tends to the compliance
// C and an approach-retract on a flat gives the quasi-static forces.
TEST(CantileverMode, LongSubstepsGiveTheQuasiStaticCantilever) {
  const physics::Cantilever beam(paper_cantilever());
  TipInteractionParameters ip;
  ip.friction_coefficient = 0.0;
  const TipInteraction ti(ip, beam);
  const CantileverMode mode(on(), beam);
  const surface::HeightMap flat = surface::make_height_map(64, 64, 1e-6, 1e-6);
  CantileverModeState ms;
  const double h = 60.0 * mode.decay_time();  // e^-60: the free motion is gone
  TipCoupling k;
  TipInteractionState qs, dyn;
  double worst = 0.0;
  for (double z = 3e-9; z > -3e-9; z -= 1e-11) {
    const double xi_free = mode.free_deflection(ms, h);
    k.compliance = ti.residual_compliance() + ms.gamma * ti.mode_shape() * ti.mode_shape().transpose();
    k.p_BT_free_S = xi_free * ti.mode_shape();
    ti.step(flat, Vec3(0.5e-6, 0.5e-6, z), Vec3::Zero(), qs);
    ti.step(flat, Vec3(0.5e-6, 0.5e-6, z), Vec3::Zero(), k, dyn);
    mode.advance(ms, ti.mode_shape().dot(dyn.output.f_T_S));
    ASSERT_EQ(qs.output.md.attached, dyn.output.md.attached) << z;
    worst = std::max(worst, std::abs(qs.output.normal_force - dyn.output.normal_force));
    EXPECT_NEAR(ms.deflection, ti.beam_normal().dot(dyn.output.p_BT_S), 1e-20);
  }
  EXPECT_NEAR((k.compliance - ti.compliance()).norm(), 0.0, 1e-12 * ti.compliance().norm());
  // The residual r = g - g0 - c f of each solve is below 1e-13 m; times the
  // contact stiffness (~1e3 N/m) that bounds the force difference.
  EXPECT_LT(worst, 2e-10);
  EXPECT_EQ(qs.counters.jumps_in, 1u);
  EXPECT_EQ(dyn.counters.jumps_in, 1u);
}

}  // namespace telenano::slave
