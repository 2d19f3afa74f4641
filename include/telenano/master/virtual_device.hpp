// The virtual device: the GUI's mouse and keyboard as a haptic device.
//
// The GUI thread moves a cursor (mouse for x-y, keyboard or wheel for z) with
// set_cursor(); the stylus M is tied to the cursor by a virtual spring of
// stiffness `spring_stiffness` and is pushed by the commanded force, so the
// user "feels" a force as a visible offset f / k between the cursor and the
// stylus drawn on screen. The stylus has a small mass and critical damping,
// so it settles without ringing at any force the controller sends. The cursor
// is clamped to the workspace box of the spec, centred on the origin of D.
//
// Threads: set_cursor()/set_buttons() from one GUI thread, read()/write_force()
// from the haptic thread; they meet in a triple buffer (no lock, no wait).
#pragma once

#include <atomic>
#include <cstdint>

#include "telenano/core/triple_buffer.hpp"
#include "telenano/master/haptic_device.hpp"

namespace telenano::master {

struct VirtualDeviceParams {
  double spring_stiffness = 100.0;  // cursor-stylus spring [N/m]: 1 N shows as 10 mm
  double stylus_mass = 0.05;        // virtual stylus mass [kg]
  double damping_ratio = 1.0;       // of the stylus on its spring [-]
};

// Spec of the virtual device: a Touch's forces and workspace, 6 DOF sensed
// only in name (the mouse gives 3).
DeviceSpec virtual_device_spec();

class VirtualDevice final : public HapticDevice {
 public:
  // Throws InvalidParameter for non-positive stiffness/mass/damping ratio.
  explicit VirtualDevice(const VirtualDeviceParams& params = {}, const DeviceSpec& spec = virtual_device_spec());

  // GUI thread: where the mouse/keyboard put the cursor, in D [m]
  // (non-finite input is ignored). Real-time safe.
  void set_cursor(const Vec3& p_DM_cursor) noexcept;
  // GUI thread: buttons (kButtonDeadman, kButtonClutch). Real-time safe.
  void set_buttons(std::uint32_t buttons) noexcept { buttons_.store(buttons, std::memory_order_relaxed); }

  // Haptic thread: the cursor last taken by read() [m] and the offset
  // stylus - cursor the GUI should draw [m].
  const Vec3& cursor() const noexcept { return cursor_; }
  Vec3 offset() const noexcept { return stylus_p_ - cursor_; }

 private:
  void do_open() override;
  DeviceStatus do_read(double dt, DeviceState& out) noexcept override;
  DeviceStatus do_write_force(const Vec3& f_DM) noexcept override;

  VirtualDeviceParams params_;
  struct Cursor {
    double x = 0.0, y = 0.0, z = 0.0;  // [m]
  };
  TripleBuffer<Cursor> cursor_in_;
  std::atomic<std::uint32_t> buttons_{kButtonDeadman};
  Vec3 cursor_ = Vec3::Zero();
  Vec3 stylus_p_ = Vec3::Zero();
  Vec3 stylus_v_ = Vec3::Zero();
  Vec3 force_ = Vec3::Zero();
  double t_ = 0.0;
  std::uint64_t sequence_ = 0;
};

}  // namespace telenano::master
