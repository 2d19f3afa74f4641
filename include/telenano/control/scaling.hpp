// Scaling between the macro world (device frame D) and the nano world
// (sample frame S), paper Sec. 4.3, eq. 9: x_s -> alpha_p x_m.
//
// p_ST* = p_S0 + alpha_p R_SD (p_DM - p_D0)        position, [m]
// v_ST* = alpha_p R_SD v_DM                        velocity, [m/s]
// f_DM  = alpha_f R_SD^T f_T_S                     force reflected to the hand, [N]
//
// alpha_p = position_scale (the paper's range is 1e-5 ... 1e-7; we accept
// kMinPositionScale ... kMaxPositionScale, one decade beyond on each side, and
// refuse anything else), alpha_f = force_scale (operator force / tip force:
// nN at the tip -> tenths of N at the hand is 1e7 ... 1e9). (p_D0, p_S0) is
// the indexing pair, moved by the clutch. R_SD rotates D into S; for a
// PHANToM on a desk (y up, z towards the user) and a sample with z up,
// phantom_to_sample() gives x_S = x_D, y_S = -z_D, z_S = y_D.
#pragma once

#include <Eigen/Core>

#include "telenano/core/math.hpp"

namespace telenano::control {

using Mat3 = Eigen::Matrix3d;  // 3x3 matrix, meaning and unit given by the name

inline constexpr double kMinPositionScale = 1e-8;  // [-]
inline constexpr double kMaxPositionScale = 1e-4;  // [-]
inline constexpr double kMinForceScale = 1.0;      // [-]
inline constexpr double kMaxForceScale = 1e12;     // [-]

struct Scaling {
  double position_scale = 1e-6;  // alpha_p [-]
  double force_scale = 1e8;      // alpha_f [-]
  Mat3 R_SD = Mat3::Identity();  // rotation of D into S (orthonormal, det +1)
};

// PHANToM desk mounting: device y up maps to sample z up, device z (towards
// the user) maps to sample -y.
Mat3 phantom_to_sample();

// Throws InvalidParameter naming "position_scale", "force_scale" or "R_SD"
// when a value is outside the ranges above or R_SD is not a rotation (within
// 1e-9). Not real-time.
void validate(const Scaling& scaling);

// Real-time helpers (noexcept, no allocation).
inline Vec3 scale_position(const Scaling& s, const Vec3& p_DM, const Vec3& p_D0, const Vec3& p_S0) noexcept {
  return p_S0 + s.position_scale * (s.R_SD * (p_DM - p_D0));
}
inline Vec3 scale_velocity(const Scaling& s, const Vec3& v_DM) noexcept { return s.position_scale * (s.R_SD * v_DM); }
// The master position that corresponds to slave position p_ST (inverse map).
inline Vec3 unscale_position(const Scaling& s, const Vec3& p_ST, const Vec3& p_D0, const Vec3& p_S0) noexcept {
  return p_D0 + (s.R_SD.transpose() * (p_ST - p_S0)) / s.position_scale;
}
inline Vec3 reflect_force(const Scaling& s, const Vec3& f_T_S) noexcept {
  return s.force_scale * (s.R_SD.transpose() * f_T_S);
}

}  // namespace telenano::control
