// The first flexural mode of the slave's cantilever: an option of the
// simulated AFM (SimulatedAfmParameters::cantilever_mode), off by default,
// where the quasi-static eq. 2 compliance holds at every substep.
//
// Model. The mode's coordinate is the beam's normal deflection at the tip,
// xi = n_b . u [m] (the d_theta of eq. 2; u the tip's deflection p_BT_S,
// notation.md), with the rest of the beam in static
// equilibrium under the tip force F: u = D F + phi xi (TipInteraction::
// mode_shape() and residual_compliance()). Then
//   m xi'' + b xi' + kz xi = phi . F,
//   m = kz / (2 pi f0)^2 [kg],  b = sqrt(kz m) / Q [N s/m]  (damping ratio 1/(2Q)),
// whose static solution xi = n_b^T C F gives back the quasi-static cantilever.
//
// Discretisation over a substep h, for any damping (Q > 0):
//   the linear part exactly (the transition over h, as for the stage's
//   flexure), and the tip force held over the substep at its value at the
//   END of it (implicit):
//     xi(h) = xi_free + gamma F_m,   xi'(h) = v_free + gamma_v F_m,   F_m = phi . F,
//     gamma = (1 - Phi_yy) / kz [m/N],  gamma_v = Phi_yv / m [m/(N s)],
//   with xi_free, v_free the free motion over h. The tip then sees
//     u = phi xi_free + (D + gamma phi phi^T) F,
//   a TipCoupling, and the tip-sample equilibrium is solved with the mode
//   instead of before it, by the same walk and jump rules as the quasi-static
//   cantilever (the nonlinear MD force needs no explicit stability limit).
//
// Stability and accuracy. The free motion is exact at any h. The force's
// effect is first order in h: with a repulsive contact (df/dg < 0) the hold
// acts like backward Euler and damps, never grows; an attraction steeper than
// the coupling is the physical instability and appears as a jump of the MD
// state. So any h is stable, but the mode is resolved only for
// h <= T0 / kMinStepsPerPeriod (T0 = 1/f0): SimulatedAfm flags coarser
// substeps (status_flags::kModeUnresolved) instead of refusing them, since dt
// is known only at step(dt). For h much longer than the decay time 2Q/(2 pi f0)
// gamma -> 1/kz and the coupling tends to C: the quasi-static cantilever.
//
// What is not modelled: the higher modes, the base's acceleration acting on
// the tip's mass (the stage moves nm at kHz: m a ~ pN), and the mode's own
// Brownian motion (the bridge adds the equilibrium thermal noise kB T / kz,
// force_sensor.hpp).
//
// Model (read-only) and state (plain data) apart; every member marked
// noexcept is real-time safe (no allocation, lock or I/O).
#pragma once

#include <array>
#include <optional>

#include "telenano/physics/cantilever.hpp"

namespace telenano::slave {

// Substeps per mode period below which the mode counts as unresolved: the
// end-of-substep force hold errs by O(h / T0), 5 % of the period at 20.
inline constexpr double kMinStepsPerPeriod = 20.0;

struct CantileverModeParameters {
  bool enabled = false;  // false: the quasi-static cantilever (eq. 2 compliance)
  // First flexural resonance f0 [Hz], finite and > 0. Empty: the beam's own,
  // physics::Cantilever::resonance_frequency() (needs cantilever.youngs_modulus
  // and density; 171.8 kHz for the paper's beam). The mode's mass follows kz:
  // with a calibrated kz (the paper's 8 N/m against eq. 1's 15 N/m) give the
  // measured f0 when it is known.
  std::optional<double> f0;
  // Quality factor Q [-], finite and > 0. Air damping of a rectangular beam
  // (Sader 1998, J. Appl. Phys. 84:64, with his rectangular correction) gives
  // Q = 338 for the paper's beam at 172 kHz in air at 25 C (Re = 43); losses
  // in the beam and its clamp only lower it.
  double q = 300.0;
};

struct CantileverModeState {
  double deflection = 0.0;  // xi = n_b . u [m] (> 0 towards the sample, like d_theta)
  double velocity = 0.0;    // xi' [m/s]
  // Discretisation of the substep in use (recomputed when it changes).
  double cached_h = -1.0;       // [s]
  std::array<double, 4> phi{};  // transition over h: (yy [-], yv [s], vy [1/s], vv [-])
  double gamma = 0.0;           // deflection per modal force held over h [m/N]
  double gamma_v = 0.0;         // rate per modal force held over h [m/(N s)]
};

class CantileverMode {
 public:
  // Setup: validates (InvalidParameter "cantilever_mode.f0", "cantilever_mode.q";
  // f0 empty needs the beam's E and density) whether or not `enabled` is set.
  CantileverMode(const CantileverModeParameters& params, const physics::Cantilever& cantilever);

  const CantileverModeParameters& parameters() const noexcept { return p_; }
  double resonance() const noexcept { return f0_; }        // f0 in use [Hz]
  double period() const noexcept { return 1.0 / f0_; }     // T0 [s]
  double quality_factor() const noexcept { return p_.q; }  // Q [-]
  double stiffness() const noexcept { return k_; }         // kz [N/m]
  double mass() const noexcept { return m_; }              // m [kg]
  double damping() const noexcept { return b_; }           // b [N s/m]
  // Free decay time 2Q / (2 pi f0) of the amplitude (1/e) [s].
  double decay_time() const noexcept { return 2.0 * m_ / b_; }

  // Real-time: h [s] resolves the mode (h <= T0 / kMinStepsPerPeriod).
  bool resolves(double h) const noexcept { return h * f0_ * kMinStepsPerPeriod <= 1.0; }

  // Real-time: caches the discretisation of h [s] > 0 (when it changed) and
  // returns the deflection xi_free [m] the mode reaches over h with no force.
  double free_deflection(CantileverModeState& s, double h) const noexcept;
  // Real-time: ends that substep with the modal force F_m = phi . F [N] held
  // over it; updates the deflection and rate. Non-finite F_m: held at 0.
  void advance(CantileverModeState& s, double modal_force) const noexcept;

 private:
  void discretise(CantileverModeState& s, double h) const noexcept;

  CantileverModeParameters p_;
  double f0_ = 0.0, k_ = 0.0, m_ = 0.0, b_ = 0.0;
};

}  // namespace telenano::slave
