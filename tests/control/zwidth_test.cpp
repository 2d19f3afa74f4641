// The Z-width model (control/zwidth.hpp) against the Colgate-Schenkel bound.
#include "telenano/control/zwidth.hpp"

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/master/device_specs.hpp"

namespace telenano::control {
namespace {

// For a sampled spring on a mass-damper the exact stability limit tends to
// 2 c / T as c T / m -> 0 (Colgate & Schenkel 1997); here c T / m is 0.01 at
// 1 kHz and the hand's spring and the wall's frequency (omega T <= 0.06 at
// the limit) shift it by a few per cent. The runs give 0.99 .. 1.12.
constexpr double kBoundRatioLow = 0.95;
constexpr double kBoundRatioHigh = 1.2;

TEST(ZWidth, TheSimulatedLimitIsTheBoundWithTheHandsDamping) {
  for (const auto& e : master::kDeviceSpecs) {
    for (double rate : {1000.0, 10000.0}) {
      const ZWidth z = zwidth(zwidth_params(e.spec, rate, false));
      SCOPED_TRACE(std::string(e.key) + " at " + std::to_string(rate) + " Hz");
      // The hand only adds damping: never below the device's own bound.
      EXPECT_GE(z.k_max, z.bound);
      EXPECT_GT(z.bound_with_hand, z.bound);
      EXPECT_GT(z.k_max, kBoundRatioLow * z.bound_with_hand);
      EXPECT_LT(z.k_max, kBoundRatioHigh * z.bound_with_hand);
      EXPECT_LT(z.k_unstable / z.k_max, 1.0 + 2.0 * zwidth_params(e.spec, rate, false).relative_tolerance);
    }
  }
}

TEST(ZWidth, TheBoundIsTwiceTheDampingOverThePeriod) {
  EXPECT_DOUBLE_EQ(passivity_bound(0.51, 0.0, 1000.0), 1020.0);
  EXPECT_DOUBLE_EQ(passivity_bound(0.51, 0.21, 1000.0), 600.0);
  EXPECT_DOUBLE_EQ(passivity_bound(0.51, -0.21, 10000.0), 6000.0);
  EXPECT_DOUBLE_EQ(passivity_bound(0.2, 0.5, 1000.0), 0.0);
  // The derived device damping puts the datasheet stiffness on the bound.
  const master::DeviceSpec& touch = master::find_device_spec("touch").spec;
  EXPECT_DOUBLE_EQ(passivity_bound(device_damping(touch), 0.0, touch.servo_rate), touch.max_stiffness);
  EXPECT_THROW(passivity_bound(0.5, 0.0, 0.0), InvalidParameter);
}

TEST(ZWidth, VirtualDampingNarrowsThePassiveRangeButStabilisesTheWall) {
  const master::DeviceSpec& touch = master::find_device_spec("touch").spec;
  ZWidthParams p = zwidth_params(touch, 1000.0, false);
  p.virtual_damping = 0.5;  // [N s/m]: the passivity bound drops by 2 B / T = 1000 N/m
  const ZWidth z = zwidth(p);
  EXPECT_NEAR(z.bound_with_hand, 2.0 * (p.damping + p.hand.damping - 0.5) * 1000.0, 1e-9);
  // Passivity is sufficient, not necessary: the damper the backward
  // difference makes still dissipates, and the wall stays stable up to
  // about 2 (b + b_h + B) / T (the stability limit of the sampled wall).
  const double stability = 2.0 * (p.damping + p.hand.damping + 0.5) * 1000.0;
  EXPECT_GT(z.k_max, kBoundRatioLow * stability);
  EXPECT_LT(z.k_max, kBoundRatioHigh * stability);
  EXPECT_GT(z.k_max, zwidth(zwidth_params(touch, 1000.0, false)).k_max);
}

TEST(ZWidth, TenKilohertzRendersAtLeastFiveTimesStifferWalls) {
  for (const auto& e : master::kDeviceSpecs) {
    const DeviceZWidth d = device_zwidth(e.spec);
    EXPECT_GE(d.at_10k.k_max, 5.0 * d.at_1k.k_max) << e.key;
    EXPECT_GE(d.at_10k_passivity.k_max, 5.0 * d.at_1k_passivity.k_max) << e.key;
  }
}

TEST(ZWidth, ThePassivityControllerDoesNotNarrowTheRange) {
  for (const auto& e : master::kDeviceSpecs) {
    const DeviceZWidth d = device_zwidth(e.spec);
    EXPECT_GE(d.at_1k_passivity.k_max, d.at_1k.k_max) << e.key;
    EXPECT_GE(d.at_10k_passivity.k_max, d.at_10k.k_max) << e.key;
  }
}

TEST(ZWidth, AWallBelowTheLimitSettlesAndAboveItKeepsBouncing) {
  const ZWidthParams p = zwidth_params(master::find_device_spec("touch").spec, 1000.0, false);
  const double limit = zwidth(p).k_max;
  const WallRun soft = run_wall(p, 0.5 * limit);
  EXPECT_FALSE(soft.sustained());
  EXPECT_LT(soft.tail_energy, 1e-3 * soft.peak_energy);  // decays by orders of magnitude over 150 periods
  const WallRun stiff = run_wall(p, 1.5 * limit);
  EXPECT_TRUE(stiff.sustained());
  EXPECT_GT(stiff.peak_energy, 10.0 * 0.5 * (p.mass + p.hand.mass) * p.impact_speed * p.impact_speed);
}

TEST(ZWidth, BadParametersNameTheField) {
  ZWidthParams p;
  p.rate_hz = 0.0;
  try {
    zwidth(p);
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "rate_hz");
  }
  p = ZWidthParams{};
  p.hand.mass = 0.0;
  EXPECT_THROW(zwidth(p), InvalidParameter);
  p = ZWidthParams{};
  p.periods = 2;
  EXPECT_THROW(run_wall(p, 100.0), InvalidParameter);
  EXPECT_THROW(run_wall(ZWidthParams{}, -1.0), InvalidParameter);
}

}  // namespace
}  // namespace telenano::control
