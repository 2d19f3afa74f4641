#include "telenano/master/replay_device.hpp"

#include <cmath>
#include <string>

#include "telenano/core/error.hpp"

namespace telenano::master {
namespace {
constexpr double kSnap = 1e-6;  // a read within this of a frame's time returns the frame itself [s]
}

ReplayDevice::ReplayDevice(std::vector<ReplayFrame> frames, const DeviceSpec& spec)
    : HapticDevice(spec), frames_(std::move(frames)) {
  if (frames_.empty()) throw InvalidParameter("replay frames", 0.0, "need at least one frame");
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const auto& f = frames_[i];
    if (!std::isfinite(f.t) || !f.p_DM.allFinite() || !f.v_DM.allFinite())
      throw InvalidParameter("replay frame " + std::to_string(i), f.t, "values must be finite");
    if (i > 0 && !(f.t > frames_[i - 1].t))
      throw InvalidParameter("replay frame " + std::to_string(i) + " time", f.t, "times must strictly increase");
  }
}

void ReplayDevice::do_open() {
  t_ = frames_.front().t;
  cursor_ = 0;
  sequence_ = 0;
}

DeviceStatus ReplayDevice::do_read(double dt, DeviceState& out) noexcept {
  // The first read returns the first frame; every later one advances by dt.
  if (sequence_ > 0 && dt > 0.0 && std::isfinite(dt)) t_ += dt;
  while (cursor_ + 1 < frames_.size() && frames_[cursor_ + 1].t <= t_ + kSnap) ++cursor_;
  const ReplayFrame& a = frames_[cursor_];
  out.sequence = ++sequence_;
  out.buttons = a.buttons;
  if (std::abs(t_ - a.t) <= kSnap || cursor_ + 1 == frames_.size()) {
    if (std::abs(t_ - a.t) <= kSnap) t_ = a.t;  // stay on the recorded clock
    out.t = t_;
    out.p_DM = a.p_DM;
    out.v_DM = a.v_DM;
    return cursor_ + 1 == frames_.size() && t_ > a.t + kSnap ? DeviceStatus::kFinished : DeviceStatus::kOk;
  }
  const ReplayFrame& b = frames_[cursor_ + 1];
  const double s = (t_ - a.t) / (b.t - a.t);
  out.t = t_;
  out.p_DM = a.p_DM + s * (b.p_DM - a.p_DM);
  out.v_DM = a.v_DM + s * (b.v_DM - a.v_DM);
  return DeviceStatus::kOk;
}

DeviceStatus ReplayDevice::do_write_force(const Vec3&) noexcept { return DeviceStatus::kOk; }

}  // namespace telenano::master
