// OpenHaptics HD backend. Compiled only when the SDK is found (see
// src/master/CMakeLists.txt); written against the OpenHaptics 3.x HDAPI
// reference. Untested here: no SDK, no device.
#include "telenano/master/openhaptics_device.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <string>

#include <HD/hd.h>

#include "telenano/core/error.hpp"
#include "telenano/core/triple_buffer.hpp"
#include "telenano/master/device_specs.hpp"

namespace telenano::master {
namespace {

// Placeholder figures until open() asks the device (HD_NOMINAL_*).
DeviceSpec initial_spec() {
  DeviceSpec s = find_device_spec("touch").spec;
  s.model = "OpenHaptics device (not opened)";
  return s;
}

std::string hd_error_text(const HDErrorInfo& e) {
  const char* text = hdGetErrorString(e.errorCode);
  return std::string(text != nullptr ? text : "unknown HD error") + " (HD error " + std::to_string(e.errorCode) +
         ", internal " + std::to_string(e.internalErrorCode) + ")";
}

}  // namespace

struct OpenHapticsDevice::Impl {
  // Written by the servo callback, read by the haptic thread.
  struct Sample {
    double p_mm[3] = {0, 0, 0};    // HD_CURRENT_POSITION [mm]
    double v_mm_s[3] = {0, 0, 0};  // HD_CURRENT_VELOCITY [mm/s]
    int buttons = 0;               // HD_CURRENT_BUTTONS bits
    std::uint64_t servo_tick = 0;  // callbacks run so far
    bool error = false;            // HD reported a device error
  };
  // Written by the haptic thread, read by the servo callback.
  struct Force {
    double f[3] = {0, 0, 0};  // [N]
  };

  HHD handle = HD_INVALID_HANDLE;
  HDSchedulerHandle callback = 0;
  bool scheduler_started = false;
  TripleBuffer<Sample> samples;
  TripleBuffer<Force> forces;
  std::atomic<bool> stop{false};
  std::uint64_t servo_tick = 0;      // servo thread only
  std::uint64_t last_seen_tick = 0;  // haptic thread only
  double stale_time = 0.0;           // haptic thread: time without a new servo tick [s]
  double servo_period = 1e-3;        // [s]
  std::uint64_t sequence = 0;        // haptic thread
  double t = 0.0;                    // haptic thread [s]

  static HDCallbackCode HDCALLBACK servo(void* data) {
    auto* self = static_cast<Impl*>(data);
    hdBeginFrame(self->handle);
    Sample& s = self->samples.write_buffer();
    hdGetDoublev(HD_CURRENT_POSITION, s.p_mm);
    hdGetDoublev(HD_CURRENT_VELOCITY, s.v_mm_s);
    hdGetIntegerv(HD_CURRENT_BUTTONS, &s.buttons);
    const Force& f = self->forces.read();
    HDdouble force[3] = {f.f[0], f.f[1], f.f[2]};
    if (self->stop.load(std::memory_order_relaxed)) force[0] = force[1] = force[2] = 0.0;
    hdSetDoublev(HD_CURRENT_FORCE, force);
    hdEndFrame(self->handle);
    const HDErrorInfo e = hdGetError();
    s.error = HD_DEVICE_ERROR(e) != 0;
    s.servo_tick = ++self->servo_tick;
    self->samples.publish();
    if (s.error) {
      // Stop rendering on any device error; the haptic thread sees kFault.
      return HD_CALLBACK_DONE;
    }
    return self->stop.load(std::memory_order_relaxed) ? HD_CALLBACK_DONE : HD_CALLBACK_CONTINUE;
  }
};

OpenHapticsDevice::OpenHapticsDevice(std::string device_name)
    : HapticDevice(initial_spec()), name_(std::move(device_name)), impl_(std::make_unique<Impl>()) {}

OpenHapticsDevice::~OpenHapticsDevice() { close(); }

void OpenHapticsDevice::do_open() {
  Impl& d = *impl_;
  d.handle = hdInitDevice(name_.empty() ? HD_DEFAULT_DEVICE : name_.c_str());
  HDErrorInfo e = hdGetError();
  if (HD_DEVICE_ERROR(e))
    throw Error("OpenHaptics device '" + (name_.empty() ? std::string("Default Device") : name_) +
                "': hdInitDevice failed: " + hd_error_text(e));
  hdMakeCurrentDevice(d.handle);

  // The spec from the device's own nominal figures (HD units: mm, N, N/mm, N/(mm/s)).
  HDdouble max_force = 0, max_cont = 0, max_stiff = 0, max_damp = 0, ws[6] = {0, 0, 0, 0, 0, 0};
  HDint in_dof = 3, out_dof = 3;
  HDint rate = 1000;
  hdGetDoublev(HD_NOMINAL_MAX_FORCE, &max_force);
  hdGetDoublev(HD_NOMINAL_MAX_CONTINUOUS_FORCE, &max_cont);
  hdGetDoublev(HD_NOMINAL_MAX_STIFFNESS, &max_stiff);
  hdGetDoublev(HD_NOMINAL_MAX_DAMPING, &max_damp);
  hdGetDoublev(HD_USABLE_WORKSPACE_DIMENSIONS, ws);
  hdGetIntegerv(HD_INPUT_DOF, &in_dof);
  hdGetIntegerv(HD_OUTPUT_DOF, &out_dof);
  hdGetIntegerv(HD_UPDATE_RATE, &rate);
  const char* model = hdGetString(HD_DEVICE_MODEL_TYPE);
  model_ = model != nullptr ? model : "OpenHaptics device";

  DeviceSpec s = spec_;
  s.model = model_;
  s.dof_sensed = in_dof;
  s.dof_actuated = out_dof;
  s.workspace_size = {1e-3 * (ws[3] - ws[0]), 1e-3 * (ws[4] - ws[1]), 1e-3 * (ws[5] - ws[2])};
  s.workspace_radius = 0.5 * std::min({s.workspace_size[0], s.workspace_size[1], s.workspace_size[2]});
  if (max_force > 0) s.max_force = max_force;
  if (max_cont > 0) s.max_continuous_force = std::min(max_cont, s.max_force);
  if (max_stiff > 0) s.max_stiffness = 1e3 * max_stiff;  // N/mm -> N/m
  if (max_damp > 0) s.max_damping = 1e3 * max_damp;      // N/(mm/s) -> N s/m
  if (rate > 0) s.servo_rate = static_cast<double>(rate);
  validate_spec(s);
  spec_ = s;
  d.servo_period = 1.0 / s.servo_rate;

  hdEnable(HD_FORCE_OUTPUT);
  d.stop.store(false);
  d.forces.write_buffer() = Impl::Force{};
  d.forces.publish();
  d.callback = hdScheduleAsynchronous(&Impl::servo, &d, HD_MAX_SCHEDULER_PRIORITY);
  hdStartScheduler();
  e = hdGetError();
  if (HD_DEVICE_ERROR(e)) {
    hdDisableDevice(d.handle);
    d.handle = HD_INVALID_HANDLE;
    throw Error("OpenHaptics device '" + model_ + "': hdStartScheduler failed: " + hd_error_text(e));
  }
  d.scheduler_started = true;
  d.last_seen_tick = 0;
  d.stale_time = 0.0;
  d.sequence = 0;
  d.t = 0.0;
}

void OpenHapticsDevice::do_calibrate() {
  const int state = hdCheckCalibration();
  if (state == HD_CALIBRATION_OK) return;
  if (state == HD_CALIBRATION_NEEDS_MANUAL_INPUT)
    throw Error("OpenHaptics device '" + model_ +
                "': calibration needs manual input (put the stylus in the inkwell or the reset pose)");
  // HD_CALIBRATION_NEEDS_UPDATE: let the device pick its supported style.
  HDint styles = 0;
  hdGetIntegerv(HD_CALIBRATION_STYLE, &styles);
  if (styles & HD_CALIBRATION_AUTO)
    hdUpdateCalibration(HD_CALIBRATION_AUTO);
  else if (styles & HD_CALIBRATION_INKWELL)
    hdUpdateCalibration(HD_CALIBRATION_INKWELL);
  else if (styles & HD_CALIBRATION_ENCODER_RESET)
    hdUpdateCalibration(HD_CALIBRATION_ENCODER_RESET);
  const HDErrorInfo e = hdGetError();
  if (HD_DEVICE_ERROR(e)) throw Error("OpenHaptics device '" + model_ + "': calibration failed: " + hd_error_text(e));
}

void OpenHapticsDevice::do_close() noexcept {
  Impl& d = *impl_;
  d.stop.store(true);
  if (d.scheduler_started) {
    hdStopScheduler();
    if (d.callback != 0) hdUnschedule(d.callback);
    d.scheduler_started = false;
    d.callback = 0;
  }
  if (d.handle != HD_INVALID_HANDLE) {
    hdDisable(HD_FORCE_OUTPUT);
    hdDisableDevice(d.handle);
    d.handle = HD_INVALID_HANDLE;
  }
}

DeviceStatus OpenHapticsDevice::do_read(double dt, DeviceState& out) noexcept {
  Impl& d = *impl_;
  const Impl::Sample& s = d.samples.read();
  if (dt > 0.0 && std::isfinite(dt)) d.t += dt;
  if (s.error) return DeviceStatus::kFault;
  if (s.servo_tick == d.last_seen_tick) {
    d.stale_time += dt > 0.0 ? dt : 0.0;
    if (d.stale_time > 2.0 * d.servo_period) return DeviceStatus::kNoData;
  } else {
    d.stale_time = 0.0;
    d.last_seen_tick = s.servo_tick;
  }
  out.t = d.t;
  out.sequence = ++d.sequence;
  out.p_DM = 1e-3 * Vec3(s.p_mm[0], s.p_mm[1], s.p_mm[2]);
  out.v_DM = 1e-3 * Vec3(s.v_mm_s[0], s.v_mm_s[1], s.v_mm_s[2]);
  out.buttons = 0;
  if (s.buttons & HD_DEVICE_BUTTON_1) out.buttons |= kButtonDeadman;
  if (s.buttons & HD_DEVICE_BUTTON_2) out.buttons |= kButtonClutch;
  return DeviceStatus::kOk;
}

DeviceStatus OpenHapticsDevice::do_write_force(const Vec3& f_DM) noexcept {
  Impl::Force& f = impl_->forces.write_buffer();
  f.f[0] = f_DM.x();
  f.f[1] = f_DM.y();
  f.f[2] = f_DM.z();
  impl_->forces.publish();
  return DeviceStatus::kOk;
}

}  // namespace telenano::master
