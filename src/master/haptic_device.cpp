#include "telenano/master/haptic_device.hpp"

#include <cmath>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::master {

const char* to_string(DeviceStatus status) noexcept {
  switch (status) {
    case DeviceStatus::kOk: return "ok";
    case DeviceStatus::kNotOpen: return "not-open";
    case DeviceStatus::kNoData: return "no-data";
    case DeviceStatus::kFault: return "fault";
    case DeviceStatus::kFinished: return "finished";
  }
  return "unknown";
}

void validate_spec(const DeviceSpec& spec) {
  if (spec.dof_sensed < 1 || spec.dof_sensed > 6)
    throw InvalidParameter("spec.dof_sensed", spec.dof_sensed, "must be in [1, 6]");
  if (spec.dof_actuated < 0 || spec.dof_actuated > spec.dof_sensed)
    throw InvalidParameter("spec.dof_actuated", spec.dof_actuated, "must be in [0, dof_sensed]");
  require_positive("spec.workspace_size.x", spec.workspace_size[0]);
  require_positive("spec.workspace_size.y", spec.workspace_size[1]);
  require_positive("spec.workspace_size.z", spec.workspace_size[2]);
  require_positive("spec.workspace_radius", spec.workspace_radius);
  require_positive("spec.max_force", spec.max_force);
  require_positive("spec.max_continuous_force", spec.max_continuous_force);
  if (spec.max_continuous_force > spec.max_force)
    throw InvalidParameter("spec.max_continuous_force", spec.max_continuous_force, "must not exceed spec.max_force");
  require_positive("spec.max_stiffness", spec.max_stiffness);
  require_positive("spec.max_damping", spec.max_damping);
  require_positive("spec.servo_rate", spec.servo_rate);
  require_non_negative("spec.position_resolution", spec.position_resolution);
  require_non_negative("spec.apparent_mass", spec.apparent_mass);
}

HapticDevice::HapticDevice(const DeviceSpec& spec) : spec_(spec) { validate_spec(spec_); }

HapticDevice::~HapticDevice() = default;

void HapticDevice::open() {
  if (open_) return;
  do_open();
  open_ = true;
  forces_enabled_ = false;
  last_force_.setZero();
}

void HapticDevice::calibrate() {
  if (!open_) throw Error(std::string(spec_.model) + ": calibrate() before open()");
  do_calibrate();
}

void HapticDevice::close() noexcept {
  if (!open_) return;
  last_force_.setZero();
  do_write_force(last_force_);
  forces_enabled_ = false;
  do_close();
  open_ = false;
}

DeviceStatus HapticDevice::read(double dt, DeviceState& out) noexcept {
  if (!open_) return DeviceStatus::kNotOpen;
  const DeviceStatus s = do_read(dt, out);
  if (s == DeviceStatus::kNoData || s == DeviceStatus::kFault) ++warnings_.no_data;
  out.forces_enabled = forces_enabled_;
  return s;
}

DeviceStatus HapticDevice::write_force(const Vec3& f_DM) noexcept {
  if (!open_) return DeviceStatus::kNotOpen;
  Vec3 f = f_DM;
  if (!f.allFinite()) {
    ++warnings_.non_finite_force;
    f.setZero();
  }
  const double magnitude = f.norm();
  if (magnitude > spec_.max_force) {
    ++warnings_.clamped_force;
    f *= spec_.max_force / magnitude;
  }
  if (!forces_enabled_) f.setZero();
  last_force_ = f;
  return do_write_force(f);
}

void HapticDevice::enable_forces() noexcept {
  if (open_) forces_enabled_ = true;
}

void HapticDevice::disable_forces() noexcept {
  forces_enabled_ = false;
  if (!open_) return;
  last_force_.setZero();
  do_write_force(last_force_);
}

}  // namespace telenano::master
