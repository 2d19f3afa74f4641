// Time-domain passivity observer and controller (Hannaford & Ryu, IEEE TRA
// 18(1), 2002) at the master port.
//
// Observer: the energy that flowed from the operator into the teleoperator
// (controller + delay + stage + contact, everything behind the device),
//
//   E(n) = E(n-1) - dt f_DM(n) . v_DM(n)       [J]
//
// where f_DM is the force the device applies to the hand. A passive
// teleoperator keeps E >= 0: it can give back at most what it received. A
// delayed loop or a stiff discretised contact can make E negative, i.e. the
// system creates energy and can go unstable.
//
// Controller: when E(n) would be negative, a variable damper
// alpha = -E(n) / (dt |v|^2) is added, f_DM -= alpha v, which dissipates
// exactly the deficit (E back to 0), alpha capped at `max_damping` [N s/m]
// (the device's stable damping; a deficit left over is carried to the next
// ticks). Below `min_speed` no damping is computed (the ratio is ill
// conditioned there). The energy is booked with the force actually sent:
// the damped force is cut to `max_force` [N] (direction kept) before it is
// booked, so a saturated device cannot hide energy from the observer.
// Real-time safe.
#pragma once

#include "telenano/core/math.hpp"

namespace telenano::control {

struct PassivityParams {
  bool enabled = false;      // false: observe only, never change the force
  double max_damping = 3.0;  // cap of the added damping [N s/m]
  double min_speed = 1e-5;   // speed below which no damping is added [m/s]
};

// Throws InvalidParameter for negative max_damping or min_speed.
void validate(const PassivityParams& params);

class PassivityController {
 public:
  // Real-time: returns the force to send (f_DM, or f_DM minus the damping
  // term when enabled and needed, cut to max_force [N]) and books the
  // energy of that force at velocity v_DM over dt.
  Vec3 apply(const PassivityParams& params, const Vec3& f_DM, const Vec3& v_DM, double dt, double max_force) noexcept;

  // Resets the energy account (on engagement). Real-time safe.
  void reset() noexcept { *this = PassivityController{}; }

  double energy() const noexcept { return energy_; }          // E(n) after the controller [J]
  double dissipated() const noexcept { return dissipated_; }  // energy removed by the damper so far [J]
  double last_damping() const noexcept { return alpha_; }     // alpha of the last tick [N s/m]
  double min_energy() const noexcept { return min_energy_; }  // lowest E seen (observer, before control) [J]

 private:
  double energy_ = 0.0;
  double dissipated_ = 0.0;
  double alpha_ = 0.0;
  double min_energy_ = 0.0;
};

}  // namespace telenano::control
