#include "telenano/master/simulated_hand.hpp"

#include <cmath>

#include "hand_dynamics.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::master {

SimulatedHand::SimulatedHand(const HandParams& hand, std::optional<Trajectory> intent, const Vec3& p0_DM,
                             const DeviceSpec& spec)
    : HapticDevice(spec), params_(hand), trajectory_(std::move(intent)), p0_(p0_DM) {
  require_positive("hand.mass", params_.mass);
  require_non_negative("hand.stiffness", params_.stiffness);
  require_non_negative("hand.damping", params_.damping);
  if (!p0_.allFinite()) throw InvalidParameter("p0_DM", p0_.norm(), "must be finite");
  do_open();
}

void SimulatedHand::do_open() {
  t_ = trajectory_ ? trajectory_->start_time() : 0.0;
  intent_ = trajectory_ ? trajectory_->at(t_).p_DM : p0_;
  if (trajectory_) buttons_ = trajectory_->at(t_).buttons;
  body_.p = intent_;
  body_.v.setZero();
  force_.setZero();
  sequence_ = 0;
}

void SimulatedHand::set_intent(const Vec3& p_DM_intent) noexcept {
  if (!trajectory_ && p_DM_intent.allFinite()) intent_ = p_DM_intent;
}

double SimulatedHand::energy() const noexcept {
  return 0.5 * params_.mass * body_.v.squaredNorm() + 0.5 * params_.stiffness * (body_.p - intent_).squaredNorm();
}

DeviceStatus SimulatedHand::do_read(double dt, DeviceState& out) noexcept {
  if (dt > 0.0 && std::isfinite(dt)) {
    const Vec3 ref0 = intent_;
    Vec3 v_ref = Vec3::Zero();
    t_ += dt;
    if (trajectory_) {
      const TrajectoryPoint tp = trajectory_->at(t_);
      intent_ = tp.p_DM;
      v_ref = tp.v_DM;
      buttons_ = tp.buttons;
    }
    detail::HandDynamics d{params_.mass, params_.stiffness, params_.damping, body_.p, body_.v};
    d.step(dt, ref0, intent_, v_ref, force_);
    body_.p = d.p;
    body_.v = d.v;
  }
  out.t = t_;
  out.sequence = ++sequence_;
  out.p_DM = body_.p;
  out.v_DM = body_.v;
  out.buttons = buttons_;
  return DeviceStatus::kOk;
}

DeviceStatus SimulatedHand::do_write_force(const Vec3& f_DM) noexcept {
  force_ = f_DM;
  return DeviceStatus::kOk;
}

}  // namespace telenano::master
