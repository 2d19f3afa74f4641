// The master side: one interface for every haptic device.
//
// Frame: everything here is in the device frame D (docs/notation.md): for a
// PHANToM/Touch x right, y up, z towards the user, origin where the vendor puts
// it (the centre of the workspace for OpenHaptics). p_DM is the stylus point M
// in D [m], v_DM its velocity [m/s], f_DM the force the device applies to the
// operator's hand at M, expressed in D [N].
//
// Life cycle (ros2_control style): open() -> calibrate() -> read()/write_force()
// every tick -> close(). open/calibrate/close are setup calls: they may block,
// allocate and throw telenano::Error. read(), write_force(), enable_forces()
// and disable_forces() are real-time safe: noexcept, no allocation, no lock,
// no I/O beyond the device's own bus; they return a status and count warnings.
//
// Every force command goes through the base class before it reaches the
// backend: a non-finite component zeroes the whole command, the magnitude is
// clamped to the spec's peak force, and nothing but zero is sent while forces
// are disabled. The controller's own limiter (control/safety.hpp) clamps to the
// continuous force and limits the rate before that; this is the last fence.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "telenano/core/math.hpp"

namespace telenano::master {

// What a read() or write_force() achieved.
enum class DeviceStatus : std::uint8_t {
  kOk = 0,        // a fresh sample was read / the force was accepted
  kNotOpen = 1,   // open() was not called (or close() was)
  kNoData = 2,    // the device did not answer this tick (bus stall, servo thread stopped)
  kFault = 3,     // the device reported an error (amplifier, calibration, overheating)
  kFinished = 4,  // a scripted or replayed device reached the end of its data (holds the last sample)
};

// Short lower-case name ("ok", "no-data", ...). Real-time safe.
const char* to_string(DeviceStatus status) noexcept;

// Button bits of DeviceState::buttons. Backends map their switches onto these.
inline constexpr std::uint32_t kButtonDeadman = 1u << 0;  // must be held for forces and motion (stylus button 1)
inline constexpr std::uint32_t kButtonClutch = 1u << 1;   // held: indexing, the stage holds (stylus button 2)

// What a device can do, at least as much as OpenHaptics' HD_NOMINAL_* queries
// and CHAI3D's cHapticDeviceInfo report. Read-only after construction.
struct DeviceSpec {
  std::string_view model;                  // vendor model name; views static storage or the device's own
  int dof_sensed = 3;                      // sensed degrees of freedom (3 = position only, 6 = with gimbal)
  int dof_actuated = 3;                    // force-feedback degrees of freedom
  std::array<double, 3> workspace_size{};  // usable workspace box along x, y, z of D [m]
  double workspace_radius = 0.0;           // radius of the largest sphere inside that box [m]
  double max_force = 0.0;                  // peak force at the nominal position [N]
  double max_continuous_force = 0.0;       // force sustainable indefinitely (24 h rating) [N]
  double max_stiffness = 0.0;              // highest stable closed-loop stiffness at servo_rate, weakest axis [N/m]
  double max_damping = 0.0;                // highest stable closed-loop damping at servo_rate [N s/m]
  double servo_rate = 1000.0;              // rate the device's servo loop runs at [Hz]
  double position_resolution = 0.0;        // nominal position resolution [m]
  double apparent_mass = 0.0;              // apparent mass at the stylus tip [kg] (0 when unknown)
};

// One sample of the device, filled by read().
struct DeviceState {
  double t = 0.0;               // device time of this sample, from its own clock or accumulated dt [s]
  std::uint64_t sequence = 0;   // advances by one for every fresh sample; a stuck value means no new data
  Vec3 p_DM = Vec3::Zero();     // stylus position in D [m]
  Vec3 v_DM = Vec3::Zero();     // stylus velocity in D [m/s]
  std::uint32_t buttons = 0;    // kButton* bits
  bool forces_enabled = false;  // whether the device currently renders forces
};

// Counters of problems seen on the real-time path (MuJoCo-style warnings).
struct DeviceWarnings {
  std::uint64_t non_finite_force = 0;  // force commands with a NaN/inf component (sent as zero)
  std::uint64_t clamped_force = 0;     // force commands above max_force (clamped, direction kept)
  std::uint64_t no_data = 0;           // reads that returned kNoData or kFault
};

// A haptic device. Exactly one owner: not copyable, not movable.
class HapticDevice {
 public:
  virtual ~HapticDevice();
  HapticDevice(const HapticDevice&) = delete;
  HapticDevice& operator=(const HapticDevice&) = delete;
  HapticDevice(HapticDevice&&) = delete;
  HapticDevice& operator=(HapticDevice&&) = delete;

  // Setup: connects to the device. Throws telenano::Error when it cannot.
  // Forces start disabled. Calling open() on an open device does nothing.
  void open();
  // Setup: brings the encoders to a known reference (inkwell, reset pose);
  // simulated devices have nothing to do. Throws Error when open() was not
  // called or calibration fails.
  void calibrate();
  // Setup: zeroes the force, disconnects. Never throws; safe to call twice.
  void close() noexcept;
  bool is_open() const noexcept { return open_; }

  const DeviceSpec& spec() const noexcept { return spec_; }

  // Real-time: reads the newest sample into `out`. Simulated devices advance
  // their model by `dt` [s] first, under the force last written. On anything
  // but kOk and kFinished `out` keeps the last good sample (its sequence does
  // not advance).
  DeviceStatus read(double dt, DeviceState& out) noexcept;

  // Real-time: commands the force on the operator's hand f_DM [N] (checked as
  // described at the top of this file). Returns kNotOpen when closed.
  DeviceStatus write_force(const Vec3& f_DM) noexcept;

  // Real-time: switch force rendering. Disabling also sends a zero force now.
  void enable_forces() noexcept;
  void disable_forces() noexcept;
  bool forces_enabled() const noexcept { return forces_enabled_; }

  // The force last passed to the backend, after the checks [N].
  const Vec3& last_force() const noexcept { return last_force_; }
  const DeviceWarnings& warnings() const noexcept { return warnings_; }

 protected:
  explicit HapticDevice(const DeviceSpec& spec);

  // Backend hooks. do_open/do_calibrate may throw; the others are real-time.
  virtual void do_open() {}
  virtual void do_calibrate() {}
  virtual void do_close() noexcept {}
  virtual DeviceStatus do_read(double dt, DeviceState& out) noexcept = 0;
  // Receives a checked force: finite, |f| <= max_force, zero when disabled.
  virtual DeviceStatus do_write_force(const Vec3& f_DM) noexcept = 0;

  DeviceSpec spec_;

 private:
  bool open_ = false;
  bool forces_enabled_ = false;
  Vec3 last_force_ = Vec3::Zero();
  DeviceWarnings warnings_{};
};

// Validates a spec for use by a device or a controller: positive finite
// workspace, forces (continuous <= peak), stiffness, damping, servo rate, DOF
// in [1, 6] with actuated <= sensed. Throws InvalidParameter naming the field.
void validate_spec(const DeviceSpec& spec);

}  // namespace telenano::master
