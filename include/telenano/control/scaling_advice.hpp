// Whether a choice of scales (scaling.hpp) fits the haptic device: the
// stiffness the hand feels against the device's Z-width (zwidth.hpp), the
// largest reflected force against the device's peak force, and the force
// resolution the hand gets. Formulas in docs/control.md, "Scaling advisor":
//
//   k_tip  = 1 / (1/kz + 1/k_contact)        the cantilever in series with the contact [N/m]
//   felt   = alpha_f alpha_p k_tip            [N/m]   (x_tip = alpha_p x_dev, F_dev = alpha_f F_tip)
//   margin = k_max / felt                     [-]     (> 1: inside the device's range)
//   max_force_N        = alpha_f F_tip_max    [N]     against the device's peak force
//   force_resolution_N = alpha_f dF_tip       [N]     one ADC step of the tip force
//
// Not real-time (builds strings).
#pragma once

#include <string>
#include <vector>

namespace telenano::control {

// The slave's side, in tip units.
struct TipSide {
  double cantilever_stiffness = 8.0;  // kz [N/m] (the paper's calibrated lever, Sec. 5)
  double contact_stiffness = 0.0;     // tip-sample contact [N/m], > 0; 0: rigid (k_tip = kz)
  double max_force = 0.0;             // largest tip force the slave senses and allows [N], > 0
  double force_resolution = 0.0;      // one ADC step of the force estimate [N], > 0
};

struct ScalingAdviceInput {
  double position_scale = 1e-6;  // alpha_p [-] (the paper's, configs/paper.toml)
  double force_scale = 5e6;      // alpha_f [-] (the paper's, configs/paper.toml)
  TipSide tip;
  double k_max = 0.0;              // the device's Z-width at its loop rate [N/m], > 0
  double device_peak_force = 0.0;  // DeviceSpec::max_force [N], > 0
};

struct ScalingAdvice {
  double tip_stiffness = 0.0;         // k_tip [N/m]
  double felt_stiffness = 0.0;        // [N/m]
  double k_max = 0.0;                 // [N/m]
  double margin = 0.0;                // k_max / felt [-]
  double max_force = 0.0;             // alpha_f F_tip_max [N]
  double device_peak_force = 0.0;     // [N]
  double force_resolution = 0.0;      // alpha_f dF_tip [N]
  bool stiffness_exceeded = false;    // felt > k_max
  bool force_exceeded = false;        // max_force > device_peak_force
  std::vector<std::string> warnings;  // one sentence per exceeded limit
};

// Throws InvalidParameter naming "alpha_p", "alpha_f", "kz", "contact_stiffness",
// "max_tip_force", "force_resolution", "k_max" or "device_peak_force" for a
// non-finite or out-of-range value.
ScalingAdvice advise_scaling(const ScalingAdviceInput& in);

}  // namespace telenano::control
