// The stack's force filter: its noise model is the instrument's sensor, it is
// on by default and can be switched off, and the loop records both forces.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/master/device_specs.hpp"
#include "telenano/runtime/loop_sample.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::runtime {
namespace {

// The tip held 2 um above the Fig. 5 tips: nothing but the sensor's noise in the force.
StackConfig free_tip() {
  StackConfig c;
  c.surface = "synthetic:tips,xres=128,yres=128";
  c.start_clearance = 2e-6;
  c.profile.name = "hold";
  c.profile.hold_time = 5.0;
  return c;
}

TEST(StackForceFilter, OnByDefaultWithTheSensorsNoise) {
  const StackConfig c = free_tip();
  EXPECT_EQ(c.force_filter, control::ForceFilter::kKalman);
  TeleopStack stack(c);
  const control::ForceEstimatorParams& f = stack.controller().params().force_filter;
  EXPECT_EQ(f.mode, control::ForceFilter::kKalman);
  EXPECT_EQ(f.tracking_index, control::kDefaultTrackingIndex);
  EXPECT_EQ(f.gate, control::kDefaultForceGate);
  EXPECT_EQ(f.free_lateral_tracking_index, control::kDefaultFreeLateralTrackingIndex);
  // The instrument's own sensor gives the same figures.
  const Vec3 noise = stack.afm().sensor().force_noise(0.5 * c.session.rate_hz);
  EXPECT_EQ(f.measurement_noise, noise);
  std::printf("sensed force noise: x %.4g N, y %.4g N, z %.4g N\n", noise.x(), noise.y(), noise.z());
  // The paper's sensor read at 1 kHz: the thermal terms in band are pN, the
  // electronics' 0.3 mV and the ADC step are left: 10.3 pm of d_theta on
  // 8.3 N/m (0.087 nN) and 3.36 nN (+ 3.42 / sqrt 12) in Fy (docs/slave.md).
  EXPECT_NEAR(noise.z(), 0.087e-9, 0.01e-9);
  EXPECT_EQ(noise.x(), noise.z());
  EXPECT_NEAR(noise.y(), 3.5e-9, 0.2e-9);
}

TEST(StackForceFilter, TheNoiseModelIsTheNoiseTheSlaveReads) {
  TeleopStack stack(free_tip());
  Session& s = stack.session();
  const Vec3 sigma = stack.controller().params().force_filter.measurement_noise;
  double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0}, fed2[3] = {0, 0, 0};
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    s.tick();
    const SessionSnapshot& snap = s.latest();
    ASSERT_FALSE(snap.sensed.in_contact);
    for (int a = 1; a < 3; ++a) {
      sum[a] += snap.sensed.f_T_S[a];
      sum2[a] += snap.sensed.f_T_S[a] * snap.sensed.f_T_S[a];
      fed2[a] += snap.out.f_fed_S[a] * snap.out.f_fed_S[a];
    }
  }
  for (int a = 1; a < 3; ++a) {
    const double mean = sum[a] / n, sd = std::sqrt(sum2[a] / n - mean * mean);
    std::printf("axis %d: sensed SD %.4g N (model %.4g N), fed RMS %.4g N\n", a, sd, sigma[a], std::sqrt(fed2[a] / n));
    EXPECT_NEAR(sd, sigma[a], 0.15 * sigma[a]) << "axis " << a;
    // What is fed back has the steady state's share of it: sqrt(0.556) = 0.75
    // on z, and out of contact sqrt(0.101) = 0.32 on the lateral y (lambda_free).
    const double share = a == 2 ? 0.75 : 0.32;
    EXPECT_NEAR(std::sqrt(fed2[a] / n), share * sd, 0.1 * share * sd) << "axis " << a;
  }
}

TEST(StackForceFilter, OffFeedsTheSensedForceAndBadSettingsAreRefused) {
  StackConfig c = free_tip();
  c.force_filter = control::ForceFilter::kOff;
  TeleopStack stack(c);
  EXPECT_EQ(stack.controller().params().force_filter.mode, control::ForceFilter::kOff);
  // The loop sample carries both; off, they are the same sample.
  Session& s = stack.session();
  for (int k = 0; k < 50; ++k) s.tick();
  const SessionSnapshot& snap = s.latest();
  const LoopSample ls =
      make_loop_sample(snap.t, snap.tick, snap.device, snap.device_status, snap.sensed, snap.out, snap.control_status);
  EXPECT_EQ(to_vec3(ls.f_fed_S), snap.out.f_fed_S);

  const auto refused = [](StackConfig bad) {
    try {
      (void)stack_controller_params(bad, master::find_device_spec("touch").spec);
    } catch (const InvalidParameter& e) {
      return e.parameter();
    }
    return std::string("accepted");
  };
  StackConfig bad = free_tip();
  bad.force_filter_gate = -1.0;
  EXPECT_EQ(refused(bad), "force_filter.gate");
  bad = free_tip();
  bad.force_filter_tracking_index = 0.0;
  EXPECT_EQ(refused(bad), "force_filter.tracking_index");
}

}  // namespace
}  // namespace telenano::runtime
