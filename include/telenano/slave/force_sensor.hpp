// The piezoresistive deflection sensor of the slave's cantilever and the tip
// force estimated from it (paper Sec. 3.2, 5).
//
// Chain, per channel, each substep:
//   coordinate d [m] + thermal noise N(0, kB T / k)  (equipartition)
//   -> bridge  V = d / sensitivity  [V]
//   -> + electronic noise N(0, sigma_V^2)  -> ADC: clamp to +-range, quantise to 2 range / 2^bits
//   -> measured coordinate d_m = V_adc * sensitivity.
// Normal channel: d = d_theta, k = kz, 34.4 nm/V (paper Sec. 5, calibrated on
// hard silicon). Lateral channel: d = y_phi = H phi, the twist's share of d_y
// (Cantilever::torsion_fraction(); lateral bending does not turn the beam's
// end), k = k_phi (the torsional stiffness referred to the tip), and by
// default the sensitivity s_n (3 H) / (2 l) that one detector gain per radian
// of end angle gives (docs/slave.md, "Lateral channel"): 0.999 nm/V for the
// paper's beam. The reading reports d_y = y_phi / torsion_fraction.
// The thermal term is the part of the mode's Brownian motion inside the
// reading's bandwidth B (the anti-aliasing filter of a reading taken every
// dt: B = 1 / (2 dt)). Below its resonance f0 a mode of quality Q has the flat
// one-sided spectrum 2 kB T / (pi k f0 Q) [m^2/Hz] (Butt & Jaschke 1995), so
// the reading sees the fraction 2 B / (pi f0 Q) of kB T / k: 2.5e-3 of the RMS
// for the paper's beam at 1 kHz (flexural f0 172 kHz, Q 300). Without a
// bandwidth, or without the beam's E and density, the whole kB T / k stays.
// The optional dynamic mode (cantilever_mode.hpp) is driven by the tip force
// only, so this term still stands for its Brownian motion.
//
// Force estimation from the measured deflections (eq. 2 senses 2.5 DOF: d_theta
// mixes Fx and Fz, d_y gives Fy):
//   kSurfaceNormal: the force in the x-z plane is taken along the contact
//     normal n that the slave knows from its map: Fxz = f (n_x, n_z),
//     f = d_theta / (dtheta_per_fx n_x + dtheta_per_fz n_z);
//   kDecoupled: the probe moves in y-z only (paper Sec. 3.2's decoupled force
//     feedback), Fx = 0 and Fz = d_theta / dtheta_per_fz.
// Fy = d_y / (1/k_phi + 1/ky) = k_phi s_lat V_lat in both. Real-time safe: measure() and estimate() are
// noexcept, allocate nothing.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>

#include "telenano/core/math.hpp"
#include "telenano/physics/cantilever.hpp"
#include "telenano/slave/cantilever_mode.hpp"
#include "telenano/slave/rng.hpp"

namespace telenano::slave {

struct BridgeParameters {
  double sensitivity = 34.4e-9;  // normal deflection per bridge volt [m/V], > 0 (paper Sec. 5)
  // Torsional tip displacement y_phi = H phi per volt [m/V], > 0; empty: the
  // end-angle detector's value lateral_sensitivity_from_normal() (docs/slave.md).
  std::optional<double> lateral_sensitivity;
  // Bridge + amplifier noise, RMS at the ADC in a 1 kHz reading [V], >= 0: 10 pm of d_theta, of the
  // order of the 0.1 A piezoresistive levers resolve (Tortonese et al. 1993; docs/slave.md).
  double electronic_noise = 0.3e-3;
  double adc_range = 10.0;      // ADC full scale +-range [V], > 0
  int adc_bits = 16;            // ADC resolution [-], 1 .. 31
  double temperature = 298.15;  // for the thermal deflection noise [K], >= 0 (0: off)
};

// The lateral sensitivity [m/V] of a detector that reads the beam's end angle
// with one gain per radian: the normal channel's s_n relates d_theta to the
// end slope 3 d_theta / (2 l), the lateral one y_phi to the twist y_phi / H,
// so s_lat = s_n * slope_per_deflection / twist_per_lateral_displacement =
// s_n 3 H / (2 l) (docs/slave.md, "Lateral channel").
double lateral_sensitivity_from_normal(double normal_sensitivity, const physics::Cantilever& cantilever) noexcept;

enum class ForceEstimation : std::uint8_t {
  kSurfaceNormal = 0,  // Fx-Fz split along the contact normal (3-D feedback)
  kDecoupled = 1,      // y-z motion only, Fx = 0 (paper's decoupled mode)
};

// One reading of the sensor.
struct BridgeReading {
  double voltage = 0.0;             // normal bridge output after the ADC [V]
  double lateral_voltage = 0.0;     // lateral bridge output after the ADC [V]
  double deflection = 0.0;          // measured d_theta [m]
  double lateral_deflection = 0.0;  // measured d_y [m] (from the twist, y_phi / torsion_fraction)
  bool saturated = false;           // a channel hit the ADC's full scale
};

class ForceSensor {
 public:
  // Validates (InvalidParameter "sensor.sensitivity", "sensor.lateral_sensitivity",
  // "sensor.electronic_noise", "sensor.adc_range", "sensor.adc_bits", "sensor.temperature").
  // The thermal band takes f0 (when set) and Q from `modes`, for the
  // flexural and the torsional mode (cantilever_mode.hpp's defaults: Sader's Q in air).
  ForceSensor(const BridgeParameters& params, const physics::Cantilever& cantilever,
              const CantileverModeParameters& modes = {});

  const BridgeParameters& parameters() const noexcept { return p_; }
  // RMS thermal noise of d_theta and of y_phi [m]: sqrt(kB T / kz), sqrt(kB T / k_phi).
  double thermal_rms() const noexcept { return thermal_rms_; }
  double lateral_thermal_rms() const noexcept { return lateral_thermal_rms_; }
  // ADC step [V].
  double lsb() const noexcept { return lsb_; }
  // The lateral sensitivity in use [m/V] and the estimated Fy per lateral
  // volt, k_phi * s_lat [N/V] (the ADC step and the electronic noise in
  // newtons are lsb() and electronic_noise times it).
  double lateral_sensitivity() const noexcept { return lateral_sensitivity_; }
  double lateral_force_per_volt() const noexcept { return lateral_sensitivity_ * k_phi_; }

  // The fraction of kB T / k a reading of bandwidth B [Hz] sees, per channel
  // [-]: min(1, 2 B / (pi f0 Q)); 1 for B = inf or an unknown f0.
  double thermal_band_fraction(double bandwidth) const noexcept;
  double lateral_thermal_band_fraction(double bandwidth) const noexcept;

  // The RMS noise of one reading of the estimated tip force per axis of S [N]
  // for a reading of bandwidth B [Hz] (a tick's 1 / (2 dt)): on each channel
  // the thermal term in that band, the electronic noise and the ADC step
  // (uniform, step / sqrt(12)) in quadrature; the normal channel's over
  // |dtheta_per_fz| gives x and z (the split of a flat contact, and of the
  // decoupled mode), the lateral one's volts times lateral_force_per_volt()
  // gives y (docs/control.md, "Measurement noise R").
  Vec3 force_noise(double bandwidth) const noexcept;

  // One reading from the true deflections d_theta, d_y [m], through a
  // readout of bandwidth B [Hz] (inf: the whole thermal variance). Real-time safe.
  BridgeReading measure(double deflection, double lateral_deflection, Rng& rng,
                        double bandwidth = std::numeric_limits<double>::infinity()) const noexcept;

  // The tip force in S [N] from measured deflections and the contact normal
  // n_S (unit; only used by kSurfaceNormal, and only its x-z part). When the
  // normal gives no usable split (|denominator| tiny), falls back to kDecoupled.
  // Real-time safe.
  Vec3 estimate(double deflection, double lateral_deflection, const Vec3& n_S, ForceEstimation mode) const noexcept;

 private:
  double quantise(double v, bool& saturated) const noexcept;

  BridgeParameters p_;
  double dfx_, dfz_, lateral_compliance_, torsion_fraction_, k_phi_, lateral_sensitivity_;
  double thermal_rms_, lateral_thermal_rms_;
  double flexural_f0_ = 0.0, torsional_f0_ = 0.0;  // [Hz], 0: unknown
  double quality_factor_ = 1.0;                    // [-]
  double lsb_;
};

}  // namespace telenano::slave
