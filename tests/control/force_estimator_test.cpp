#include "telenano/control/force_estimator.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"
#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"

namespace telenano::control {
namespace {

constexpr double kTick = 1e-3;  // 1 kHz [s]

// The paper's sensor, roughly: 0.2 nN on the normal channel's axes, 7.7 nN on the lateral one.
ForceEstimatorParams kalman(double gate = kDefaultForceGate) {
  ForceEstimatorParams p;
  p.mode = ForceFilter::kKalman;
  p.measurement_noise = Vec3(0.2e-9, 7.7e-9, 0.2e-9);
  p.gate = gate;
  return p;
}

// The estimate's z after feeding z(k) = signal(k) on every axis, one tick each.
template <class Signal>
std::vector<double> filter_z(const ForceEstimatorParams& p, int ticks, Signal&& signal) {
  ForceEstimator e;
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(ticks));
  for (int k = 0; k < ticks; ++k) out.push_back(e.update(p, Vec3::Constant(signal(k)), false, kTick, true).z());
  return out;
}

// Phase [rad] of y(k) = a sin(w k) + b cos(w k) = A sin(w k + phi) over ticks
// [from, to), w = omega T [rad per tick], by least squares.
double phase_of(const std::vector<double>& y, double w, int from, int to) {
  double ss = 0.0, sc = 0.0, cc = 0.0, ys = 0.0, yc = 0.0;
  for (int k = from; k < to; ++k) {
    const double s = std::sin(w * k), c = std::cos(w * k), v = y[static_cast<std::size_t>(k)];
    ss += s * s;
    sc += s * c;
    cc += c * c;
    ys += v * s;
    yc += v * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return std::atan2(b, a);
}

TEST(ForceEstimator, KalatasGainsAreTheFiltersSteadyState) {
  // lambda = 1: sqrt(lambda^2 + 8 lambda) = 3, alpha = 3/4, beta = 1/2.
  const AlphaBeta one = steady_state_gains(1.0);
  EXPECT_NEAR(one.alpha, 0.75, 1e-15);
  EXPECT_NEAR(one.beta, 0.5, 1e-15);
  // The filter starts at the steady state: a small innovation after any
  // number of quiet ticks moves the force by alpha and the rate by beta / T,
  // with lambda_free's gains on x and y out of contact.
  const ForceEstimatorParams p = kalman();
  const AlphaBeta g = steady_state_gains(p.tracking_index);
  const AlphaBeta free = steady_state_gains(p.free_lateral_tracking_index);
  for (bool contact : {true, false}) {
    for (int quiet : {1, 5, 200}) {
      ForceEstimator e;
      for (int k = 0; k < quiet; ++k) e.update(p, Vec3::Zero(), contact, kTick, true);
      const Vec3 kick = 0.5 * p.measurement_noise;
      e.update(p, kick, contact, kTick, true);
      for (int a = 0; a < 3; ++a) {
        const AlphaBeta& ga = contact || a == 2 ? g : free;
        EXPECT_NEAR(e.estimate()[a], ga.alpha * kick[a], 1e-6 * kick[a]) << quiet << " axis " << a;
        EXPECT_NEAR(e.rate()[a] * kTick, ga.beta * kick[a], 1e-6 * kick[a]) << quiet << " axis " << a;
      }
    }
  }
  EXPECT_NEAR(g.alpha, 0.6455, 1e-4);
  EXPECT_NEAR(g.beta, 0.3275, 1e-4);
}

TEST(ForceEstimator, GroupDelayStaysBelowOneTickUpTo100HzAt1kHz) {
  const AlphaBeta g = steady_state_gains(kDefaultTrackingIndex);
  // From the transfer function (docs/control.md): zero at DC, 0.94 tick at most below 100 Hz.
  EXPECT_NEAR(group_delay_ticks(g, 1e-6), 0.0, 1e-9);
  const double worst = max_group_delay_ticks(g, 100.0, kTick);
  EXPECT_LE(worst, 1.0);
  EXPECT_NEAR(worst, 0.94, 0.01);
  EXPECT_LE(max_group_delay_ticks(g, 50.0, kTick), 0.53);

  // Measured: sinusoids through the filter itself (1 N RMS noise assumed, so
  // the gate never acts on the 1 N signal), the phase fitted over whole periods.
  ForceEstimatorParams p = kalman();
  p.measurement_noise = Vec3::Ones();
  const auto phase_at = [&](double f_hz) {
    const double w = 2.0 * kPi * f_hz * kTick;
    const auto y = filter_z(p, 6000, [&](int k) { return std::sin(w * k); });
    return phase_of(y, w, 2000, 6000);  // after the start's transient (poles of radius sqrt(1 - alpha))
  };
  for (double f : {5.0, 20.0, 50.0, 80.0, 100.0}) {
    const double w = 2.0 * kPi * f * kTick;
    // Phase delay (the lag of the sinusoid) at most one tick.
    const double lag = -phase_at(f) / w;
    EXPECT_LE(lag, 1.0) << f << " Hz";
    // Group delay from two neighbouring frequencies, against the formula.
    const double df = 0.5;
    const double measured = -(phase_at(f + df) - phase_at(f - df)) / (2.0 * kPi * 2.0 * df * kTick);
    EXPECT_NEAR(measured, group_delay_ticks(g, w), 0.02) << f << " Hz";
    EXPECT_LE(measured, 1.0) << f << " Hz";
  }
}

TEST(ForceEstimator, ARampIsTrackedWithoutLag) {
  // 1 uN/s on an axis with 1 nN of noise.
  ForceEstimatorParams p = kalman();
  p.measurement_noise = Vec3::Constant(1e-9);
  const double slope = 1e-6 * kTick;  // [N per tick]
  const auto y = filter_z(p, 400, [&](int k) { return slope * k; });
  // The constant-rate model's steady state follows a ramp exactly (zero group delay at DC).
  for (int k = 300; k < 400; ++k) EXPECT_NEAR(y[static_cast<std::size_t>(k)], slope * k, 1e-6 * slope) << k;
}

TEST(ForceEstimator, APullOffStepReachesTheHandInTheSameTick) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01;
  const double step = -80e-9;  // the silicon pair's pull-off [N]
  for (bool by_contact : {false, true}) {
    // by_contact: the contact flag changes with the step and the gate is off;
    // else the flag stays and the gate sees the innovation (a pull-off is
    // on the normal channel: z, 0.2 nN of noise).
    const ForceEstimatorParams p = kalman(by_contact ? 0.0 : kDefaultForceGate);
    ForceEstimator e;
    const Vec3 before(0.0, 0.0, 20e-9);
    const Vec3 after = before + Vec3(0.0, by_contact ? step : 0.0, step);
    for (int k = 0; k < 500; ++k) {
      const Vec3 noise(0.0, p.measurement_noise.y() * n01(rng), p.measurement_noise.z() * n01(rng));
      const bool jumped = k >= 400;
      const Vec3& f = e.update(p, (jumped ? after : before) + noise, !(by_contact && jumped), kTick, true);
      if (k == 400) {
        EXPECT_TRUE(e.last_reset()) << by_contact;
        // At least 90 % of the step in the tick it happens.
        EXPECT_LE(f.z() - before.z(), 0.9 * step) << by_contact;
        if (by_contact) {
          EXPECT_LE(f.y() - before.y(), 0.9 * step);
        }
      }
    }
    EXPECT_EQ(by_contact ? e.contact_resets() : e.gate_resets(), 1u) << by_contact;
  }
  // Without gate or flag the filter itself has 99 % of it one tick later
  // (alpha + (1 - alpha)(alpha + beta)), with an overshoot after: the gate spares the hand that.
  ForceEstimatorParams plain = kalman(0.0);
  plain.reset_on_contact_change = false;
  const auto y = filter_z(plain, 402, [&](int k) { return k >= 400 ? step : 0.0; });
  EXPECT_NEAR(y[400], 0.6455 * step, 1e-3 * std::abs(step));
  EXPECT_LE(y[401], 0.9 * step);
}

TEST(ForceEstimator, WhiteNoiseShrinksByTheSteadyStateRatio) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;
  const ForceEstimatorParams p = kalman();
  const AlphaBeta g = steady_state_gains(p.tracking_index);
  // Variance ratio of the alpha-beta filter (Bar-Shalom et al., Sec. 6.5).
  const double nrr =
      (2 * g.alpha * g.alpha + 2 * g.beta - 3 * g.alpha * g.beta) / (g.alpha * (4 - 2 * g.alpha - g.beta));
  ForceEstimator e;
  const int n = 200000;
  double in2 = 0.0, out2 = 0.0, step_in2 = 0.0, step_out2 = 0.0, last_in = 0.0, last_out = 0.0;
  for (int k = 0; k < n; ++k) {
    const double z = p.measurement_noise.z() * n01(rng);
    const double f = e.update(p, Vec3(0.0, 0.0, z), false, kTick, true).z();
    in2 += z * z;
    out2 += f * f;
    step_in2 += (z - last_in) * (z - last_in);
    step_out2 += (f - last_out) * (f - last_out);
    last_in = z;
    last_out = f;
  }
  EXPECT_NEAR(out2 / in2, nrr, 0.03 * nrr);
  EXPECT_NEAR(nrr, 0.556, 0.001);
  // The hand's tick-to-tick change, about half of the sensed force's.
  EXPECT_LT(std::sqrt(step_out2 / step_in2), 0.56);
  EXPECT_LT(e.gate_resets(), 5u);  // 5 RMS: practically never on the sensor's own noise
}

// The variance ratio of the steady-state alpha-beta filter (Bar-Shalom et al., Sec. 6.5).
double noise_ratio(double lambda) {
  const AlphaBeta g = steady_state_gains(lambda);
  return (2 * g.alpha * g.alpha + 2 * g.beta - 3 * g.alpha * g.beta) / (g.alpha * (4 - 2 * g.alpha - g.beta));
}

TEST(ForceEstimator, OutOfContactTheLateralNoiseStaysOffTheHand) {
  // White noise on every axis: out of contact x and y shrink by the ratio of
  // lambda_free, z (the long-range force's axis) by that of lambda; in contact
  // all three by lambda's. free_lateral_tracking_index = 0 keeps lambda everywhere.
  const ForceEstimatorParams p = kalman();
  ForceEstimatorParams same = kalman();
  same.free_lateral_tracking_index = 0.0;
  const double lateral_free = noise_ratio(kDefaultFreeLateralTrackingIndex), usual = noise_ratio(p.tracking_index);
  EXPECT_LT(lateral_free, 0.2 * usual);
  struct Case {
    const ForceEstimatorParams* params;
    bool in_contact;
    double lateral_ratio;
  };
  for (const Case& c : {Case{&p, false, lateral_free}, Case{&p, true, usual}, Case{&same, false, usual}}) {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> n01;
    ForceEstimator e;
    const int n = 200000;
    Vec3 in2 = Vec3::Zero(), out2 = Vec3::Zero();
    for (int k = 0; k < n; ++k) {
      const Vec3 z = c.params->measurement_noise.cwiseProduct(Vec3(n01(rng), n01(rng), n01(rng)));
      const Vec3& f = e.update(*c.params, z, c.in_contact, kTick, true);
      in2 += z.cwiseProduct(z);
      out2 += f.cwiseProduct(f);
    }
    for (int a = 0; a < 2; ++a) EXPECT_NEAR(out2[a] / in2[a], c.lateral_ratio, 0.05 * c.lateral_ratio) << a;
    EXPECT_NEAR(out2.z() / in2.z(), usual, 0.03 * usual);
    EXPECT_LT(e.gate_resets(), 5u);
  }
}

TEST(ForceEstimator, ALateralForceAtTheJumpInPassesInItsTick) {
  // Out of contact the lateral axes filter hard; the contact that brings a
  // friction force restarts them on the measurement, with the contact's gains.
  const ForceEstimatorParams p = kalman(0.0);
  ForceEstimator e;
  for (int k = 0; k < 200; ++k) e.update(p, Vec3::Zero(), false, kTick, true);
  const Vec3 friction(30e-9, -40e-9, -20e-9);  // [N]
  EXPECT_EQ(e.update(p, friction, true, kTick, true), friction);
  EXPECT_EQ(e.contact_resets(), 1u);
  // Then a 10 nN lateral step below the (off) gate: the in-contact filter
  // has 64.6 % of it in its tick (alpha), not lambda_free's 13 %.
  const Vec3& f = e.update(p, friction + Vec3(10e-9, 0.0, 0.0), true, kTick, true);
  EXPECT_NEAR(f.x() - friction.x(), steady_state_gains(p.tracking_index).alpha * 10e-9, 1e-12);
}

TEST(ForceEstimator, OffPassesTheSensedForceAndStaleSamplesAreHeld) {
  ForceEstimatorParams off;
  ForceEstimator e;
  const Vec3 z(1e-9, -2e-9, 3e-9);
  EXPECT_EQ(e.update(off, z, false, kTick, true), z);
  // Stale samples: the estimate holds (and is then predicted over their age).
  const ForceEstimatorParams p = kalman();
  ForceEstimator k;
  k.update(p, z, false, kTick, true);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(k.update(p, 10.0 * z, false, kTick, false), z);
  EXPECT_NE(k.update(p, z, false, kTick, true), 10.0 * z);
  k.reset();
  EXPECT_FALSE(k.initialized());
}

TEST(ForceEstimator, UpdatesAllocateNothing) {
  ASSERT_TRUE(alloc_hook_installed());
  const ForceEstimatorParams p = kalman();
  ForceEstimator e;
  AllocationGuard guard;
  for (int k = 0; k < 1000; ++k)
    e.update(p, Vec3(0.0, 1e-9 * (k % 7), 1e-9 * (k % 3)), (k / 100) % 2 == 0, kTick, k % 4 != 0);
  EXPECT_EQ(guard.count(), 0u);
}

TEST(ForceEstimator, BadParametersAreRefusedByName) {
  const auto message = [](const ForceEstimatorParams& p) {
    try {
      validate(p);
    } catch (const InvalidParameter& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ForceEstimatorParams p = kalman();
  EXPECT_EQ(message(p), "");
  p.measurement_noise.y() = 0.0;
  EXPECT_NE(message(p).find("force_filter.measurement_noise.y"), std::string::npos);
  p = kalman();
  p.tracking_index = -1.0;
  EXPECT_NE(message(p).find("force_filter.tracking_index"), std::string::npos);
  p = kalman();
  p.gate = std::nan("");
  EXPECT_NE(message(p).find("force_filter.gate"), std::string::npos);
  p = kalman();
  p.free_lateral_tracking_index = -0.1;
  EXPECT_NE(message(p).find("force_filter.free_lateral_tracking_index"), std::string::npos);
  // Off needs no noise model.
  ForceEstimatorParams off;
  EXPECT_EQ(message(off), "");
  EXPECT_EQ(parse_force_filter("--force-filter", "kalman"), ForceFilter::kKalman);
  EXPECT_EQ(parse_force_filter("--force-filter", "off"), ForceFilter::kOff);
  EXPECT_THROW(parse_force_filter("--force-filter", "median"), InvalidParameter);
  EXPECT_STREQ(to_string(ForceFilter::kKalman), "kalman");
}

}  // namespace
}  // namespace telenano::control
