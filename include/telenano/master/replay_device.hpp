// A device that replays a recorded session's master samples.
//
// Frames come from a recording (runtime/recorder_reader.hpp turns a session
// file into frames) or from anywhere else. Each read() advances the replay
// clock by dt; when the clock lands on a recorded frame (within 1 us) that
// frame is returned exactly, so replaying with the recorded tick reproduces
// the session bit for bit; between frames position and velocity are
// interpolated linearly. Past the last frame it holds the last one and reports
// kFinished. Commanded forces are accepted and ignored (the recorded operator
// already reacted to the recorded forces). Frame D.
#pragma once

#include <cstdint>
#include <vector>

#include "telenano/master/haptic_device.hpp"
#include "telenano/master/scripted_device.hpp"

namespace telenano::master {

struct ReplayFrame {
  double t = 0.0;             // sample time [s]
  Vec3 p_DM = Vec3::Zero();   // stylus position [m]
  Vec3 v_DM = Vec3::Zero();   // stylus velocity [m/s]
  std::uint32_t buttons = 0;  // kButton* bits
};

class ReplayDevice final : public HapticDevice {
 public:
  // Throws InvalidParameter when `frames` is empty, has non-finite values or
  // times that do not strictly increase.
  explicit ReplayDevice(std::vector<ReplayFrame> frames, const DeviceSpec& spec = scripted_device_spec());

  std::size_t frame_count() const noexcept { return frames_.size(); }
  double time() const noexcept { return t_; }

 private:
  void do_open() override;
  DeviceStatus do_read(double dt, DeviceState& out) noexcept override;
  DeviceStatus do_write_force(const Vec3& f_DM) noexcept override;

  std::vector<ReplayFrame> frames_;
  std::size_t cursor_ = 0;  // index of the last frame at or before t_
  double t_ = 0.0;
  std::uint64_t sequence_ = 0;
};

}  // namespace telenano::master
