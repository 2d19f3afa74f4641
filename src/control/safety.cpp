#include "telenano/control/safety.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "telenano/control/teleop_types.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::control {

void validate(const ForceLimits& l) {
  require_positive("max_force", l.max_force);
  require_positive("max_force_rate", l.max_force_rate);
}

namespace {

// `to`, or the point `rate * dt` from `from` towards it when it is farther:
// the rate limit of a force or a setpoint over one tick. A bad dt moves nothing.
Vec3 rate_limited(const Vec3& from, const Vec3& to, double rate, double dt, std::uint32_t& fl,
                  std::uint32_t flag) noexcept {
  const double step_max = rate * (dt > 0.0 && std::isfinite(dt) ? dt : 0.0);
  const Vec3 d = to - from;
  const double step = d.norm();
  if (!(step > step_max)) return to;
  fl |= flag;
  return from + d * (step_max / step);
}

}  // namespace

Vec3 ForceLimiter::limit(const ForceLimits& l, const Vec3& f_DM, double dt, std::uint32_t& fl) noexcept {
  Vec3 f = f_DM;
  if (!f.allFinite()) {
    fl |= flags::kNonFiniteInput;
    f.setZero();
  }
  f = rate_limited(last_, f, l.max_force_rate, dt, fl, flags::kForceRateLimited);
  const double magnitude = f.norm();
  if (magnitude > l.max_force) {
    fl |= flags::kForceClamped;
    f *= l.max_force / magnitude;
  }
  last_ = f;
  return f;
}

void validate(const StageLimits& l) {
  static const char* axis[3] = {"x", "y", "z"};
  require_finite("stage p_min", l.p_min);
  require_finite("stage p_max", l.p_max);
  for (int i = 0; i < 3; ++i)
    if (!(l.p_min[i] < l.p_max[i]))
      throw InvalidParameter(std::string("stage p_max.") + axis[i], l.p_max[i], "must exceed p_min");
  require_positive("stage max_speed", l.max_speed);
  require_positive("stage max_actuation", l.max_actuation);
}

Vec3 StageLimiter::limit_setpoint(const StageLimits& l, const Vec3& p_ST_ref, double dt, std::uint32_t& fl) noexcept {
  if (!p_ST_ref.allFinite()) {
    fl |= flags::kNonFiniteInput;
    return last_;
  }
  const Vec3 p = rate_limited(last_, p_ST_ref, l.max_speed, dt, fl, flags::kStageRateLimited);
  const Vec3 clamped = p.cwiseMax(l.p_min).cwiseMin(l.p_max);
  if (clamped != p) fl |= flags::kStageClamped;
  last_ = clamped;
  return clamped;
}

Vec3 StageLimiter::limit_actuation(const StageLimits& l, const Vec3& u_S, std::uint32_t& fl) noexcept {
  Vec3 u = u_S;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(u[i])) {
      fl |= flags::kNonFiniteInput;
      u[i] = 0.0;
    }
  }
  const Vec3 clamped = u.cwiseMax(-l.max_actuation).cwiseMin(l.max_actuation);
  if (clamped != u) fl |= flags::kStageClamped;
  return clamped;
}

}  // namespace telenano::control
