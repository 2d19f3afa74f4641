// A device that plays a trajectory: a stiff, tireless operator.
//
// The stylus follows the trajectory exactly whatever force is commanded (the
// force is accepted, checked and kept in last_force() for inspection). Used by
// tests, demos and the paper's experiments (approach-retract, Fig. 8; lateral
// touch, Fig. 9) and by the simulated hand as its intent. Frame D throughout.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "telenano/master/haptic_device.hpp"

namespace telenano::master {

// One point of a trajectory.
struct Waypoint {
  double t = 0.0;                          // time [s]
  Vec3 p_DM = Vec3::Zero();                // stylus position in D [m]
  std::uint32_t buttons = kButtonDeadman;  // buttons held from this waypoint on
};

// What a trajectory says at one instant.
struct TrajectoryPoint {
  Vec3 p_DM = Vec3::Zero();   // position [m], linear between waypoints
  Vec3 v_DM = Vec3::Zero();   // velocity [m/s] of the segment (zero outside the trajectory)
  std::uint32_t buttons = 0;  // buttons of the segment's first waypoint
  bool finished = false;      // t is past the last waypoint
};

// Piecewise-linear trajectory. Immutable after construction.
class Trajectory {
 public:
  // Throws InvalidParameter for fewer than 1 waypoint, non-finite values or
  // times that do not strictly increase.
  explicit Trajectory(std::vector<Waypoint> waypoints);

  // Real-time safe (binary search, no allocation).
  TrajectoryPoint at(double t) const noexcept;
  double start_time() const noexcept { return waypoints_.front().t; }
  double end_time() const noexcept { return waypoints_.back().t; }
  const std::vector<Waypoint>& waypoints() const noexcept { return waypoints_; }

  // Reads a CSV file with a header line and columns t,x,y,z[,buttons]
  // (SI: s and m; buttons an integer bit mask, default kButtonDeadman).
  // Lines starting with '#' are comments. Throws FileError / FormatError
  // naming the file, the line and the problem.
  static Trajectory from_csv(const std::filesystem::path& path);

  // Built-in profiles (paper Sec. 5). All keep the deadman button held.
  // Approach-retract along -y of D (down for a PHANToM): from p_start go down
  // by `depth` [m] in `approach_time` [s], hold `hold_time` [s], come back in
  // `retract_time` [s].
  static Trajectory approach_retract(const Vec3& p_start, double depth, double approach_time, double hold_time,
                                     double retract_time);
  // Lateral sweep along x of D: `cycles` triangle periods of amplitude
  // +-width/2 [m] around p_center, period `period` [s].
  static Trajectory lateral_sweep(const Vec3& p_center, double width, double period, int cycles);
  // Raster in the horizontal x-z plane of D: `lines` lines of length `width`
  // [m] along x, each taking `line_time` [s], stepping by height/(lines-1) [m]
  // along z between lines (boustrophedon), starting at p_corner.
  static Trajectory raster(const Vec3& p_corner, double width, double height, int lines, double line_time);

 private:
  std::vector<Waypoint> waypoints_;
};

// Spec used by scripted and replay devices unless given one: a Touch's
// figures (they behave as an ideal Touch that never tires).
DeviceSpec scripted_device_spec();

class ScriptedDevice final : public HapticDevice {
 public:
  explicit ScriptedDevice(Trajectory trajectory, const DeviceSpec& spec = scripted_device_spec());

  // Real-time: time since open() [s], accumulated from read()'s dt.
  double time() const noexcept { return t_; }

 private:
  void do_open() override;
  DeviceStatus do_read(double dt, DeviceState& out) noexcept override;
  DeviceStatus do_write_force(const Vec3& f_DM) noexcept override;

  Trajectory trajectory_;
  double t_ = 0.0;
  std::uint64_t sequence_ = 0;
};

}  // namespace telenano::master
