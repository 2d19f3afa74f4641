#include "telenano/master/scripted_device.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/master/device_specs.hpp"

namespace telenano::master {

Trajectory::Trajectory(std::vector<Waypoint> waypoints) : waypoints_(std::move(waypoints)) {
  if (waypoints_.empty()) throw InvalidParameter("trajectory waypoints", 0.0, "need at least one waypoint");
  for (std::size_t i = 0; i < waypoints_.size(); ++i) {
    const auto& w = waypoints_[i];
    if (!std::isfinite(w.t) || !w.p_DM.allFinite())
      throw InvalidParameter("trajectory waypoint " + std::to_string(i), w.t, "time and position must be finite");
    if (i > 0 && !(w.t > waypoints_[i - 1].t))
      throw InvalidParameter("trajectory waypoint " + std::to_string(i) + " time", w.t, "times must strictly increase");
  }
}

TrajectoryPoint Trajectory::at(double t) const noexcept {
  TrajectoryPoint out;
  const auto& w = waypoints_;
  if (!(t >= w.front().t)) {  // before the start (or NaN): hold the first point
    out.p_DM = w.front().p_DM;
    out.buttons = w.front().buttons;
    return out;
  }
  if (t >= w.back().t) {
    out.p_DM = w.back().p_DM;
    out.buttons = w.back().buttons;
    out.finished = t > w.back().t;
    return out;
  }
  // First waypoint with time > t; the segment is [it - 1, it].
  const auto it = std::upper_bound(w.begin(), w.end(), t, [](double value, const Waypoint& p) { return value < p.t; });
  const Waypoint& a = *(it - 1);
  const Waypoint& b = *it;
  const double span = b.t - a.t;
  const double s = (t - a.t) / span;
  out.p_DM = a.p_DM + s * (b.p_DM - a.p_DM);
  out.v_DM = (b.p_DM - a.p_DM) / span;
  out.buttons = a.buttons;
  return out;
}

Trajectory Trajectory::from_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw FileError(path.string(), "cannot open trajectory file");
  std::vector<Waypoint> points;
  std::string line;
  bool header_seen = false;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;
      if (line.rfind("t,", 0) != 0)
        throw FormatError(path.string(), "trajectory CSV",
                          "line " + std::to_string(line_no) + ": header must start with 't,x,y,z'");
      continue;
    }
    std::istringstream fields(line);
    std::string cell;
    double v[5] = {0, 0, 0, 0, static_cast<double>(kButtonDeadman)};
    int n = 0;
    while (std::getline(fields, cell, ',') && n < 5) {
      try {
        std::size_t used = 0;
        v[n] = std::stod(cell, &used);
        if (cell.find_first_not_of(" \t", used) != std::string::npos) throw std::invalid_argument(cell);
      } catch (const std::exception&) {
        throw FormatError(path.string(), "trajectory CSV",
                          "line " + std::to_string(line_no) + ", column " + std::to_string(n + 1) + ": '" + cell +
                              "' is not a number");
      }
      ++n;
    }
    if (n < 4) throw FormatError(path.string(), "trajectory CSV", "line " + std::to_string(line_no) + ": need t,x,y,z");
    if (!(v[4] >= 0.0 && v[4] < 4294967296.0 && v[4] == std::floor(v[4])))
      throw FormatError(path.string(), "trajectory CSV",
                        "line " + std::to_string(line_no) + ": buttons must be a non-negative integer");
    points.push_back({v[0], Vec3(v[1], v[2], v[3]), static_cast<std::uint32_t>(v[4])});
  }
  if (points.empty()) throw FormatError(path.string(), "trajectory CSV", "no waypoints");
  try {
    return Trajectory(std::move(points));
  } catch (const InvalidParameter& e) {
    throw FormatError(path.string(), "trajectory CSV", e.what());
  }
}

Trajectory Trajectory::approach_retract(const Vec3& p_start, double depth, double approach_time, double hold_time,
                                        double retract_time) {
  require_positive("depth", depth);
  require_positive("approach_time", approach_time);
  require_non_negative("hold_time", hold_time);
  require_positive("retract_time", retract_time);
  const Vec3 p_low = p_start - Vec3(0.0, depth, 0.0);
  std::vector<Waypoint> w{{0.0, p_start, kButtonDeadman}, {approach_time, p_low, kButtonDeadman}};
  if (hold_time > 0.0) w.push_back({approach_time + hold_time, p_low, kButtonDeadman});
  w.push_back({approach_time + hold_time + retract_time, p_start, kButtonDeadman});
  return Trajectory(std::move(w));
}

Trajectory Trajectory::lateral_sweep(const Vec3& p_center, double width, double period, int cycles) {
  require_positive("width", width);
  require_positive("period", period);
  if (cycles < 1) throw InvalidParameter("cycles", cycles, "must be >= 1");
  const Vec3 dx(0.5 * width, 0.0, 0.0);
  std::vector<Waypoint> w{{0.0, p_center, kButtonDeadman}};
  for (int c = 0; c < cycles; ++c) {
    const double t0 = c * period;
    w.push_back({t0 + 0.25 * period, p_center + dx, kButtonDeadman});
    w.push_back({t0 + 0.75 * period, p_center - dx, kButtonDeadman});
    w.push_back({t0 + period, p_center, kButtonDeadman});
  }
  return Trajectory(std::move(w));
}

Trajectory Trajectory::raster(const Vec3& p_corner, double width, double height, int lines, double line_time) {
  require_positive("width", width);
  require_non_negative("height", height);
  require_positive("line_time", line_time);
  if (lines < 1) throw InvalidParameter("lines", lines, "must be >= 1");
  if (lines > 1 && !(height > 0.0)) throw InvalidParameter("height", height, "must be > 0 for more than one line");
  const double step = lines > 1 ? height / (lines - 1) : 0.0;
  // Each line takes line_time; moving to the next line takes a tenth of it.
  const double step_time = 0.1 * line_time;
  std::vector<Waypoint> w;
  double t = 0.0;
  for (int i = 0; i < lines; ++i) {
    const bool forward = i % 2 == 0;
    const Vec3 start = p_corner + Vec3(forward ? 0.0 : width, 0.0, i * step);
    const Vec3 end = p_corner + Vec3(forward ? width : 0.0, 0.0, i * step);
    if (i > 0) t += step_time;
    w.push_back({t, start, kButtonDeadman});
    t += line_time;
    w.push_back({t, end, kButtonDeadman});
  }
  return Trajectory(std::move(w));
}

DeviceSpec scripted_device_spec() { return find_device_spec("touch").spec; }

ScriptedDevice::ScriptedDevice(Trajectory trajectory, const DeviceSpec& spec)
    : HapticDevice(spec), trajectory_(std::move(trajectory)) {}

void ScriptedDevice::do_open() {
  t_ = trajectory_.start_time();
  sequence_ = 0;
}

DeviceStatus ScriptedDevice::do_read(double dt, DeviceState& out) noexcept {
  if (dt > 0.0 && std::isfinite(dt)) t_ += dt;
  const TrajectoryPoint p = trajectory_.at(t_);
  out.t = t_;
  out.sequence = ++sequence_;
  out.p_DM = p.p_DM;
  out.v_DM = p.v_DM;
  out.buttons = p.buttons;
  return p.finished ? DeviceStatus::kFinished : DeviceStatus::kOk;
}

DeviceStatus ScriptedDevice::do_write_force(const Vec3&) noexcept { return DeviceStatus::kOk; }

}  // namespace telenano::master
