// The Z-width of a haptic device: the stiffest virtual wall it renders
// without sustained oscillation (Colgate & Brown, "Factors affecting the
// Z-width of a haptic display", IEEE ICRA 1994; Colgate & Schenkel, J. Robotic
// Systems 14(1), 1997). docs/control.md, "Z-width", has the model and the
// table for every device of master/device_specs.hpp.
//
// Model, one axis: the device's moving mass m and physical damping b plus the
// operator's hand (master/simulated_hand.hpp: mass m_h, grip spring k_h,
// damping b_h, pushing into the wall with a steady force) against a sampled
// unilateral wall F = -K x - B v_bd for x > 0 (penetration), sampled every
// T = 1/rate. The force computed from the sample at t_k is held over
// [t_k, t_k+1) (the zero-order hold; the device loop writes the force it
// computed from the position it just read), v_bd is the backward-difference
// velocity (x_k - x_k-1)/T. Optionally the Hannaford-Ryu passivity controller
// (passivity.hpp) sits between the wall and the device, as in the bilateral
// controller. Between samples the continuous dynamics are integrated with
// RK4 (64 steps per sample, once per parameter set: the plant is linear).
//
// Start: the device hits the wall surface at `impact_speed` while the hand
// pushes with `push_force`. Criterion (physical, deterministic): the
// oscillation energy about the wall's equilibrium,
// E = m_tot v^2 / 2 + (K + k_h) (x - x_eq)^2 / 2, is "sustained" when its peak
// over the last quarter of `periods` wall periods is at least half its peak
// over the whole run; else it decays. K is bisected on a log scale.
//
// Passivity bound (Colgate & Schenkel): b > K T / 2 + |B|, K_max = 2 (b - |B|)/T.
// It is sufficient, not necessary: the simulated (stability) limit is near
// 2 (b + b_h + B)/T, the hand's damping added and the virtual damper helping.
#pragma once

#include "telenano/control/passivity.hpp"
#include "telenano/master/haptic_device.hpp"
#include "telenano/master/simulated_hand.hpp"

namespace telenano::control {

struct ZWidthParams {
  double rate_hz = 1000.0;             // wall sample rate 1/T [Hz], > 0
  double mass = 0.045;                 // device's moving mass [kg], >= 0 (Touch datasheet's apparent mass)
  double damping = 0.51;               // device's physical damping b [N s/m], >= 0 (device_damping() of a Touch)
  master::HandParams hand;             // the operator (simulated_hand.hpp defaults); mass + `mass` > 0
  double virtual_damping = 0.0;        // wall damping B [N s/m], >= 0
  bool passivity = false;              // the Hannaford-Ryu controller between wall and device
  double passivity_max_damping = 3.0;  // its damping cap [N s/m] (ControllerParams::for_device: spec.max_damping)
  double push_force = 0.5;             // the hand's steady push into the wall [N], >= 0 (a light touch)
  double impact_speed = 5e-3;          // speed into the wall at the start [m/s], > 0 (a slow approach)
  int periods = 200;                   // run length in wall periods 2 pi sqrt(m_tot / (K + k_h)) [-], >= 8
  double relative_tolerance = 0.005;   // bisection stops when K_hi / K_lo < 1 + this [-], > 0
};

// Throws InvalidParameter naming the field ("rate_hz", "mass", "hand.mass", ...).
void validate(const ZWidthParams& params);

// The device's physical damping b [N s/m]. No vendor publishes it; we take
// the b for which the datasheet's stable stiffness is the Colgate-Schenkel
// bound at the servo rate: b = max_stiffness / (2 servo_rate) (derived).
double device_damping(const master::DeviceSpec& spec) noexcept;

// The model for `spec` at `rate_hz`: apparent_mass (0 when unpublished: the
// hand's mass carries the model), device_damping(spec), the passivity cap
// spec.max_damping as the bilateral controller uses it.
ZWidthParams zwidth_params(const master::DeviceSpec& spec, double rate_hz, bool passivity,
                           const master::HandParams& hand = {});

// Colgate-Schenkel: 2 (b - |B|) / T [N/m] (0 when |B| >= b). Throws for rate <= 0.
double passivity_bound(double damping, double virtual_damping, double rate_hz);

// What one wall run did.
struct WallRun {
  double peak_energy = 0.0;  // over the whole run [J]
  double tail_energy = 0.0;  // peak over the last quarter [J]
  long samples = 0;          // samples simulated [-]
  double port_energy = 0.0;  // the passivity observer's energy at the end [J]
  double dissipated = 0.0;   // energy the passivity controller removed [J]
  bool sustained() const noexcept { return tail_energy >= 0.5 * peak_energy; }
};

// One run of the wall of stiffness K [N/m] (> 0). Validates params.
WallRun run_wall(const ZWidthParams& params, double stiffness);

struct ZWidth {
  double k_max = 0.0;            // stiffest wall found stable [N/m] (within relative_tolerance below the limit)
  double k_unstable = 0.0;       // softest wall found oscillating [N/m]
  double bound = 0.0;            // passivity_bound(b, B, rate) [N/m]
  double bound_with_hand = 0.0;  // passivity_bound(b + b_h, B, rate) [N/m]
  int runs = 0;                  // wall runs of the bisection [-]
};

// Bisects K over [1, 1e8] N/m. k_max = 0 when even 1 N/m oscillates,
// 1e8 when nothing in the range does.
ZWidth zwidth(const ZWidthParams& params);

// A device's Z-width at the rates that matter (the 1 kHz servo loop and the
// 10 kHz the update-rate studies recommend), without and with passivity control.
struct DeviceZWidth {
  ZWidthParams model;  // zwidth_params(spec, 1000, false, hand)
  ZWidth at_1k, at_10k, at_1k_passivity, at_10k_passivity;
};
DeviceZWidth device_zwidth(const master::DeviceSpec& spec, const master::HandParams& hand = {});

}  // namespace telenano::control
