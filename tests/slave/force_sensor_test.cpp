#include "telenano/slave/force_sensor.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/slave/simulated_afm.hpp"

namespace telenano::slave {
namespace {

// The default bridge without thermal and electronic noise: only the ADC's quantisation left.
ForceSensor noiseless_bridge(const physics::Cantilever& c) {
  BridgeParameters p;
  p.electronic_noise = 0.0;
  p.temperature = 0.0;
  return ForceSensor(p, c);
}

}  // namespace

TEST(ForceSensor, RefusesBadParameters) {
  const physics::Cantilever c(paper_cantilever());
  BridgeParameters p;
  p.sensitivity = -1.0;
  EXPECT_THROW(ForceSensor(p, c), InvalidParameter);
  p = BridgeParameters{};
  p.adc_bits = 0;
  try {
    ForceSensor s(p, c);
    ADD_FAILURE();
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "sensor.adc_bits");
  }
}

// 34.4 nm/V: 1 nm of deflection reads 29.07 mV; quantised to the LSB; full scale saturates.
TEST(ForceSensor, BridgeSensitivityAndAdc) {
  const physics::Cantilever c(paper_cantilever());
  const ForceSensor s = noiseless_bridge(c);
  Rng rng(1);
  const BridgeReading r = s.measure(1e-9, 0.0, rng);
  EXPECT_NEAR(r.voltage, 1e-9 / 34.4e-9, 0.5 * s.lsb());
  EXPECT_NEAR(std::remainder(r.voltage, s.lsb()), 0.0, 1e-12);
  EXPECT_FALSE(r.saturated);
  EXPECT_TRUE(s.measure(1e-6, 0.0, rng).saturated);  // 29 V > 10 V
  EXPECT_NEAR(s.lsb(), 20.0 / 65536.0, 1e-15);
}

// Thermal noise: the variance of the measured deflection is kB T / kz
// within 5 standard errors (sqrt(2/N) relative) of N = 1e5 samples.
TEST(ForceSensor, ThermalNoiseMatchesEquipartition) {
  const physics::Cantilever c(paper_cantilever());
  BridgeParameters p;
  p.electronic_noise = 0.0;
  p.adc_bits = 31;
  const ForceSensor s(p, c);
  Rng rng(11);
  constexpr int n = 100000;
  double sum2 = 0.0, sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double d = s.measure(0.0, 0.0, rng).deflection;
    sum += d;
    sum2 += d * d;
  }
  const double var = sum2 / n - (sum / n) * (sum / n);
  const double expect = kBoltzmann * 298.15 / 8.0;
  EXPECT_NEAR(var, expect, 5.0 * std::sqrt(2.0 / n) * expect);
  EXPECT_NEAR(s.thermal_rms(), std::sqrt(expect), 1e-15);
}

// Estimation inverts eq. 2: along the contact normal (3-D) and decoupled (Fx = 0).
TEST(ForceSensor, EstimatesInvertEquationTwo) {
  const physics::Cantilever c(paper_cantilever());
  const ForceSensor s(BridgeParameters{}, c);
  const Vec3 n = Vec3(-0.3, 0.0, 1.0).normalized();
  const Vec3 f = 40e-9 * n + Vec3(0, 5e-9, 0);
  const double d = c.normal_deflection(f.x(), f.z()), dy = c.lateral_deflection(f.y());
  EXPECT_NEAR((s.estimate(d, dy, n, ForceEstimation::kSurfaceNormal) - f).norm(), 0.0, 1e-18);
  const Vec3 fz(0, 0, 25e-9);
  const Vec3 e = s.estimate(c.normal_deflection(0, fz.z()), 0.0, n, ForceEstimation::kDecoupled);
  EXPECT_NEAR((e - fz).norm(), 0.0, 1e-18);
}

// The lateral channel for the paper's beam (l = 155 um, H = 3 um, kz = 8 N/m,
// nu = 0.27, w = 50 um, t = 3 um; docs/slave.md, "Lateral channel"). Hand values:
//   k_phi = 2 kz / (3 (1 + nu) S^2), S = H / l   -> 11210.26538349373 N/m
//   s_lat = s_n 3 H / (2 l) = 34.4 nm/V * 9/310  -> 0.9987096774193549 nm/V
//   ADC step in Fy = k_phi s_lat 20 V / 2^16      -> 3.416687171916011 nN
//   thermal y_phi = sqrt(kB T / k_phi), T = 298.15 K -> 6.059699683713188e-13 m
TEST(ForceSensor, LateralSensitivityFromTheEndAngles) {
  const physics::Cantilever c(paper_cantilever());
  EXPECT_NEAR(lateral_sensitivity_from_normal(34.4e-9, c), 9.987096774193549e-10, 1e-9 * 9.987096774193549e-10);
  const ForceSensor s(BridgeParameters{}, c);
  EXPECT_NEAR(s.lateral_sensitivity(), 9.987096774193549e-10, 1e-9 * 9.987096774193549e-10);
  EXPECT_NEAR(s.lateral_force_per_volt() * s.lsb(), 3.416687171916011e-9, 1e-9 * 3.416687171916011e-9);
  EXPECT_NEAR(s.lateral_thermal_rms(), 6.059699683713188e-13, 1e-9 * 6.059699683713188e-13);
  // An explicit calibration wins over the derived value.
  BridgeParameters p;
  p.lateral_sensitivity = 2e-9;
  EXPECT_EQ(ForceSensor(p, c).lateral_sensitivity(), 2e-9);
  p.lateral_sensitivity = 0.0;
  EXPECT_THROW(ForceSensor(p, c), InvalidParameter);
}

// Noiseless, the lateral reading is the twist's share of d_y quantised to the
// LSB: Fy comes back to half an ADC step (1.7 nN), and d_y to half a step / 0.1654.
TEST(ForceSensor, LateralReadingQuantisesTheTwist) {
  const physics::Cantilever c(paper_cantilever());
  const ForceSensor s = noiseless_bridge(c);
  Rng rng(3);
  const double fy = 20e-9, dy = c.lateral_deflection(fy);
  const BridgeReading r = s.measure(0.0, dy, rng);
  EXPECT_NEAR(r.lateral_voltage, c.torsion_fraction() * dy / s.lateral_sensitivity(), 0.5 * s.lsb());
  EXPECT_NEAR(std::remainder(r.lateral_voltage, s.lsb()), 0.0, 1e-12);
  const double step_n = s.lateral_force_per_volt() * s.lsb();
  const Vec3 f = s.estimate(r.deflection, r.lateral_deflection, Vec3(0, 0, 1), ForceEstimation::kDecoupled);
  EXPECT_NEAR(f.y(), fy, 0.5 * step_n + 1e-20);
  EXPECT_NEAR(f.y(), r.lateral_voltage * s.lateral_force_per_volt(), 1e-9 * fy);
}

// Free space (zero force), thermal + electronic noise, 16-bit ADC: the
// variance of the Fy estimate is kB T k_phi + (sigma_V k_phi s_lat)^2 +
// step^2 / 12 (Sheppard; the noise is 2.2 steps RMS, so the correction holds)
// = (7.642 nN)^2, within 5 standard errors (sqrt(2/N) relative) of N = 1e5
// samples; the mean is zero within 5 sigma / sqrt(N).
TEST(ForceSensor, LateralFreeSpaceNoise) {
  const physics::Cantilever c(paper_cantilever());
  const ForceSensor s(BridgeParameters{}, c);
  Rng rng(17);
  constexpr int n = 100000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const BridgeReading r = s.measure(0.0, 0.0, rng);
    const double fy = s.estimate(r.deflection, r.lateral_deflection, Vec3(0, 0, 1), ForceEstimation::kDecoupled).y();
    sum += fy;
    sum2 += fy * fy;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  const double step = 3.416687171916011e-9, elec = 0.3e-3 * 9.987096774193549e-10 * 11210.26538349373;
  const double expect = kBoltzmann * 298.15 * 11210.26538349373 + elec * elec + step * step / 12.0;
  EXPECT_NEAR(std::sqrt(expect), 7.641985e-9, 1e-14);
  EXPECT_NEAR(var, expect, 5.0 * std::sqrt(2.0 / n) * expect);
  EXPECT_NEAR(mean, 0.0, 5.0 * std::sqrt(expect / n));
}

// The normal channel and the decoupled estimate's Fx = 0, Fz do not depend on
// the lateral channel: with the same seed the normal readings are identical to
// those of a sensor with the old lateral calibration (34.4 nm/V).
TEST(ForceSensor, DecoupledNormalChannelUnchanged) {
  const physics::Cantilever c(paper_cantilever());
  BridgeParameters old_p;
  old_p.lateral_sensitivity = 34.4e-9;
  const ForceSensor s_old(old_p, c), s_new(BridgeParameters{}, c);
  Rng a(5), b(5);
  const double d = c.normal_deflection(0.0, 30e-9), dy = c.lateral_deflection(4e-9);
  for (int i = 0; i < 1000; ++i) {
    const BridgeReading ro = s_old.measure(d, dy, a), rn = s_new.measure(d, dy, b);
    ASSERT_EQ(ro.voltage, rn.voltage);
    ASSERT_EQ(ro.deflection, rn.deflection);
    const Vec3 fo = s_old.estimate(ro.deflection, ro.lateral_deflection, Vec3(0, 0, 1), ForceEstimation::kDecoupled);
    const Vec3 fn = s_new.estimate(rn.deflection, rn.lateral_deflection, Vec3(0, 0, 1), ForceEstimation::kDecoupled);
    ASSERT_EQ(fn.x(), 0.0);
    ASSERT_EQ(fo.z(), fn.z());
  }
}

}  // namespace telenano::slave
