// The piezoresistive deflection sensor of the slave's cantilever and the tip
// force estimated from it (paper Sec. 3.2, 5).
//
// Chain, per channel (normal d_theta, lateral d_y), each substep:
//   deflection d [m] + thermal noise N(0, kB T / k)  (equipartition, k = kz or the lateral stiffness)
//   -> Wheatstone bridge  V = d / sensitivity  [V]  (paper: 34.4 nm/V, calibrated on hard silicon)
//   -> + electronic noise N(0, sigma_V^2)  -> ADC: clamp to +-range, quantise to 2 range / 2^bits
//   -> measured deflection d_m = V_adc * sensitivity.
// The thermal term is a fresh sample each substep: with the quasi-static
// cantilever the first flexural mode (172 kHz for the paper's beam) is
// faster than the substep and its fluctuation appears as white noise of the
// equilibrium variance kB T / k. The optional dynamic mode
// (cantilever_mode.hpp) is driven by the tip force only, so this term still
// stands for its Brownian motion.
//
// Force estimation from the measured deflections (eq. 2 senses 2.5 DOF: d_theta
// mixes Fx and Fz, d_y gives Fy):
//   kSurfaceNormal: the force in the x-z plane is taken along the contact
//     normal n that the slave knows from its map: Fxz = f (n_x, n_z),
//     f = d_theta / (dtheta_per_fx n_x + dtheta_per_fz n_z);
//   kDecoupled: the probe moves in y-z only (paper Sec. 3.2's decoupled force
//     feedback), Fx = 0 and Fz = d_theta / dtheta_per_fz.
// Fy = d_y / (1/k_phi + 1/ky) in both. Real-time safe: measure() and estimate() are
// noexcept, allocate nothing.
#pragma once

#include <cstdint>

#include "telenano/core/math.hpp"
#include "telenano/physics/cantilever.hpp"
#include "telenano/slave/rng.hpp"

namespace telenano::slave {

struct BridgeParameters {
  double sensitivity = 34.4e-9;          // normal deflection per bridge volt [m/V], > 0 (paper Sec. 5)
  double lateral_sensitivity = 34.4e-9;  // lateral deflection per volt [m/V], > 0
  double electronic_noise = 0.3e-3;      // bridge + amplifier noise, RMS at the ADC [V], >= 0
  double adc_range = 10.0;               // ADC full scale +-range [V], > 0
  int adc_bits = 16;                     // ADC resolution [-], 1 .. 31
  double temperature = 298.15;           // for the thermal deflection noise [K], >= 0 (0: off)
};

enum class ForceEstimation : std::uint8_t {
  kSurfaceNormal = 0,  // Fx-Fz split along the contact normal (3-D feedback)
  kDecoupled = 1,      // y-z motion only, Fx = 0 (paper's decoupled mode)
};

// One reading of the sensor.
struct BridgeReading {
  double voltage = 0.0;             // normal bridge output after the ADC [V]
  double lateral_voltage = 0.0;     // lateral bridge output after the ADC [V]
  double deflection = 0.0;          // measured d_theta [m]
  double lateral_deflection = 0.0;  // measured d_y [m]
  bool saturated = false;           // a channel hit the ADC's full scale
};

class ForceSensor {
 public:
  // Validates (InvalidParameter "sensor.sensitivity", "sensor.lateral_sensitivity",
  // "sensor.electronic_noise", "sensor.adc_range", "sensor.adc_bits", "sensor.temperature").
  ForceSensor(const BridgeParameters& params, const physics::Cantilever& cantilever);

  const BridgeParameters& parameters() const noexcept { return p_; }
  // RMS thermal noise of the normal and lateral deflections [m].
  double thermal_rms() const noexcept { return thermal_rms_; }
  double lateral_thermal_rms() const noexcept { return lateral_thermal_rms_; }
  // ADC step [V].
  double lsb() const noexcept { return lsb_; }

  // One reading from the true deflections d_theta, d_y [m]. Real-time safe.
  BridgeReading measure(double deflection, double lateral_deflection, Rng& rng) const noexcept;

  // The tip force in S [N] from measured deflections and the contact normal
  // n_S (unit; only used by kSurfaceNormal, and only its x-z part). When the
  // normal gives no usable split (|denominator| tiny), falls back to kDecoupled.
  // Real-time safe.
  Vec3 estimate(double deflection, double lateral_deflection, const Vec3& n_S, ForceEstimation mode) const noexcept;

 private:
  double quantise(double v, bool& saturated) const noexcept;

  BridgeParameters p_;
  double dfx_, dfz_, lateral_compliance_;
  double thermal_rms_, lateral_thermal_rms_;
  double lsb_;
};

}  // namespace telenano::slave
