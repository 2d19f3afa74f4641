// The stage's PD law, paper eq. 10, per axis of the sample frame S:
//
//   tau_s = Kv (alpha_p dx_m/dt - dx_s/dt) + Kp (alpha_p x_m - x_s) [+ Kff x_s*]
//
// with x_s* = alpha_p x_m the scaled setpoint (scaling.hpp) and x_s the sensed
// tip position. tau_s is the stage actuation force [N]; Kp [N/m] and Kv
// [N s/m] are diagonal (one gain per axis). The optional feedforward Kff
// [N/m] is not in the paper: a piezo stage's flexure is a spring k_stage, and
// with pure PD the steady state is x_s = Kp / (Kp + k_stage) x_s*; setting
// Kff = k_stage cancels it so that eq. 9 (x_s -> alpha_p x_m) holds exactly.
#pragma once

#include "telenano/core/math.hpp"

namespace telenano::control {

struct PdGains {
  Vec3 kp = Vec3::Zero();   // proportional gain per axis of S [N/m]
  Vec3 kv = Vec3::Zero();   // derivative gain per axis of S [N s/m]
  Vec3 kff = Vec3::Zero();  // setpoint feedforward per axis (flexure compensation) [N/m]

  // Gains that give a stage of mass `mass` [kg], flexure stiffness
  // `stage_stiffness` [N/m] and damping `stage_damping` [N s/m] a closed loop
  // of natural frequency `bandwidth` [rad/s] and damping ratio `zeta`:
  // Kp = m w^2 - k, Kv = 2 zeta m w - b (each >= 0), Kff = k when
  // `compensate_flexure`. Throws InvalidParameter for non-positive mass or
  // bandwidth, negative stiffness/damping/zeta. Not real-time.
  static PdGains for_stage(double mass, double stage_stiffness, double stage_damping, double bandwidth, double zeta,
                           bool compensate_flexure);
};

// Throws InvalidParameter ("kp", "kv", "kff") for a negative or non-finite gain.
void validate(const PdGains& gains);

// Eq. 10. Real-time safe. Non-finite inputs give a non-finite result; the
// caller (BilateralController) checks its inputs first.
inline Vec3 pd_stage_force(const PdGains& g, const Vec3& p_ST_ref, const Vec3& v_ST_ref, const Vec3& p_ST,
                           const Vec3& v_ST) noexcept {
  return g.kv.cwiseProduct(v_ST_ref - v_ST) + g.kp.cwiseProduct(p_ST_ref - p_ST) + g.kff.cwiseProduct(p_ST_ref);
}

}  // namespace telenano::control
