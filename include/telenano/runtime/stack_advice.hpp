// The scaling advisor (control/scaling_advice.hpp) for a stack
// configuration: the slave's figures from its cantilever, sensor,
// protection and contact, the device's Z-width (control/zwidth.hpp) from its
// spec, the loop rate, the passivity setting and the simulated hand.
// docs/control.md, "Scaling advisor". Not real-time.
#pragma once

#include <string>
#include <vector>

#include "telenano/control/scaling_advice.hpp"
#include "telenano/control/zwidth.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::runtime {

// The tip side of `config.afm`:
//   kz: the cantilever's normal stiffness;
//   max_force: the smaller of Fz_max (protection.max_force, else eq. 3) and
//     the sensor's full scale (adc_range volts through the bridge, as a
//     decoupled Fz estimate);
//   force_resolution: one ADC step as a decoupled Fz estimate;
//   contact_stiffness: Hertz-DMT 2 E* a at max_force plus the DMT pull-off
//     2 pi R w (the stiffest the contact gets under the allowed load).
// Throws InvalidParameter naming the bad field.
control::TipSide stack_tip_side(const StackConfig& config);

// The Z-width of config.device_spec at config.session.rate_hz with
// config.passivity and config.hand.
control::ZWidth stack_zwidth(const StackConfig& config);

// The advice for `config` with a Z-width already computed (k_max [N/m]).
control::ScalingAdvice stack_scaling_advice(const StackConfig& config, double k_max);

// stack_zwidth() remembered per device spec, rate, passivity and hand, for a
// caller that asks every frame (the GUI). Not thread-safe.
class ZWidthCache {
 public:
  const control::ZWidth& get(const StackConfig& config);

 private:
  struct Entry {
    std::string device_spec;
    double rate_hz = 0.0;
    bool passivity = false;
    master::HandParams hand;
    control::ZWidth zwidth;
  };
  std::vector<Entry> entries_;
};

}  // namespace telenano::runtime
