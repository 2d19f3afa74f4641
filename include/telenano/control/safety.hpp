// Checks on every command before it leaves the controller (libfranka style):
// finite, clamped, rate-limited. Both limiters are real-time safe and keep
// their last output as state.
#pragma once

#include <cstdint>

#include "telenano/core/math.hpp"

namespace telenano::control {

// Limits of the force sent to the device, in D.
struct ForceLimits {
  double max_force = 0.88;        // magnitude cap, normally the device's max continuous force [N]
  double max_force_rate = 200.0;  // cap of |df/dt| [N/s]: 0.2 N per 1 ms tick
};

// Throws InvalidParameter for a non-positive limit.
void validate(const ForceLimits& limits);

class ForceLimiter {
 public:
  // Real-time: `f_DM` [N] made finite (all zero if any component is not),
  // moved towards from the last output by at most max_force_rate dt, and cut
  // to max_force keeping its direction. ORs flags::kNonFiniteInput,
  // kForceRateLimited, kForceClamped into `flags` when they act.
  Vec3 limit(const ForceLimits& limits, const Vec3& f_DM, double dt, std::uint32_t& flags) noexcept;
  // Real-time: forget the last output (the next force ramps up from zero).
  void reset() noexcept { last_.setZero(); }
  const Vec3& last() const noexcept { return last_; }

 private:
  Vec3 last_ = Vec3::Zero();
};

// Limits of the stage setpoint, in S.
struct StageLimits {
  Vec3 p_min = Vec3::Constant(-50e-6);  // lower corner of the stage range [m]
  Vec3 p_max = Vec3::Constant(50e-6);   // upper corner [m]
  double max_speed = 1e-3;              // cap of |dp_ref/dt| [m/s]
  double max_actuation = 100.0;         // cap of each component of u_S [N]
};

// Throws InvalidParameter when p_min >= p_max on an axis or a cap is not positive.
void validate(const StageLimits& limits);

class StageLimiter {
 public:
  // Real-time: moves the setpoint from the last one by at most max_speed dt
  // (kStageRateLimited) and clamps it into [p_min, p_max] (kStageClamped).
  // A non-finite request keeps the last setpoint (kNonFiniteInput).
  Vec3 limit_setpoint(const StageLimits& limits, const Vec3& p_ST_ref, double dt, std::uint32_t& flags) noexcept;
  // Real-time: clamps each actuation component to +-max_actuation; a
  // non-finite one becomes zero.
  static Vec3 limit_actuation(const StageLimits& limits, const Vec3& u_S, std::uint32_t& flags) noexcept;
  // Real-time: sets the last setpoint (at start-up, to the sensed position).
  void reset(const Vec3& p_ST_ref) noexcept { last_ = p_ST_ref; }
  const Vec3& last() const noexcept { return last_; }

 private:
  Vec3 last_ = Vec3::Zero();
};

}  // namespace telenano::control
