#include "telenano/runtime/rescanner.hpp"

#include <algorithm>
#include <cmath>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::runtime {

namespace {

// Moves a w x h window at (x0, y0) inside [0, xr] x [0, yr], cut when larger.
imaging::ScanWindow fit_inside(double x0, double y0, double w, double h, double xr, double yr) {
  w = std::min(w, xr);
  h = std::min(h, yr);
  return {std::clamp(x0, 0.0, xr - w), std::clamp(y0, 0.0, yr - h), w, h};
}

void check_rescan_settings(const RescanSettings& settings) {
  if (settings.px < 8 || settings.px > 1024) {
    throw InvalidParameter("rescan.px", static_cast<double>(settings.px), "must be 8 .. 1024");
  }
  require_positive("rescan.line_rate", settings.line_rate);
  require_positive("rescan.size", settings.size);
  require_non_negative("rescan.fade", settings.fade);
}

}  // namespace

surface::HeightMap rescan_height(const slave::ScanResult& result, std::vector<std::uint8_t>* tracked) {
  surface::HeightMap height = result.channels[slave::kZSensorTrace];
  const surface::HeightMap& back = result.channels[slave::kZSensorRetrace];
  const surface::HeightMap& err = result.channels[slave::kErrorTrace];
  const surface::HeightMap& err_back = result.channels[slave::kErrorRetrace];
  if (tracked != nullptr) tracked->assign(height.data.size(), 1);
  // A line has lost the surface where its error is within a fifth of the
  // tip's free value: the lever carries under a fifth of its setpoint load
  // (or swings at over 80 % of the way to free), 5 noise SDs from tracking
  // at the defaults. free_error 0 (a hand-made result): it always follows.
  const auto follows = [&](double e) { return !(result.free_error != 0.0 && e / result.free_error > 0.8); };
  for (std::size_t i = 0; i < height.data.size(); ++i) {
    const double there = height.data[i], back_there = back.data[i];
    const bool a = follows(err.data[i]), b = follows(err_back.data[i]);
    // Off the surface the z sensor reads too high, never too low: the lower
    // of the two bounds it where neither line followed.
    const double h = a && b ? 0.5 * (there + back_there) : a ? there : b ? back_there : std::min(there, back_there);
    height.data[i] = static_cast<surface::Sample>(h);
    if (tracked != nullptr && !a && !b) (*tracked)[i] = 0;
  }
  return height;
}

imaging::ScanWindow window_around(double x, double y, double size, double xreal, double yreal) {
  return fit_inside(x - 0.5 * size, y - 0.5 * size, size, size, xreal, yreal);
}

Rescanner::Rescanner(const slave::SimulatedAfmParameters& instrument, const surface::HeightMap& scan,
                     const objects::Scene& scene, const RescanSettings& settings)
    : instrument_(instrument), settings_(settings), picture_(scan, scene, 0.0, settings.picture) {
  check_rescan_settings(settings);
  settings_.scan.line_rate = settings.line_rate;
}

void Rescanner::set_raster(std::size_t px, double line_rate) {
  RescanSettings s = settings_;
  s.px = px;
  s.line_rate = line_rate;
  set_settings(s);
}

void Rescanner::set_settings(const RescanSettings& settings) {
  check_rescan_settings(settings);
  const imaging::PictureParameters kept = settings_.picture;
  settings_ = settings;
  settings_.picture = kept;
  settings_.scan.line_rate = settings.line_rate;
}

imaging::ScanWindow Rescanner::window_around(double x, double y, double size) const {
  const surface::HeightMap& m = picture_.substrate();
  return runtime::window_around(x, y, size > 0.0 ? size : settings_.size, m.xreal, m.yreal);
}

Vec3 Rescanner::drift_at(double t) const noexcept {
  const auto& ax = instrument_.stage.axes;
  return Vec3(ax[0].drift_rate, ax[1].drift_rate, ax[2].drift_rate) * t;
}

void Rescanner::set_compensation(const Vec3& d_ref, const Vec3& v, double t_ref) noexcept {
  comp_d_ = d_ref;
  comp_v_ = v;
  comp_t_ = t_ref;
}

Vec3 Rescanner::compensation_at(double t) const noexcept { return comp_d_ + comp_v_ * (t - comp_t_); }

const Rescan& Rescanner::rescan(const surface::HeightMap& substrate, const objects::Scene& world,
                                const imaging::ScanWindow& window, double t, std::string reason) {
  const imaging::ScanWindow w = imaging::resolve_window(window, picture_.substrate());
  Rescan r;
  r.index = rescans_.size() + 1;
  r.reason = std::move(reason);
  r.window = w;
  r.t_start = t;
  // The drift the feed-forward has not taken out: the stage's window lies
  // over the sample shifted by it (the tip is at stage + drift relative to
  // the sample, and the stage at the window - compensation).
  r.drift = drift_at(t) - compensation_at(t);
  const imaging::ScanWindow on_sample =
      fit_inside(w.x0 + r.drift.x(), w.y0 + r.drift.y(), w.width, w.height, substrate.xreal, substrate.yreal);
  const std::size_t nx = settings_.px;
  const auto ny =
      std::max<std::size_t>(8, static_cast<std::size_t>(std::lround(static_cast<double>(nx) * w.height / w.width)));
  imaging::TipSource tip;
  tip.model = settings_.tip;
  surface::HeightMap image = imaging::world_image(substrate, world, on_sample, nx, ny, tip);
  // The tip meets the sample at stage + drift, so the stage's z finds the
  // surface lower by the z drift; the scan adds the drift during it.
  for (auto& v : image.data) v = static_cast<surface::Sample>(v - r.drift.z());
  slave::ScanParameters p = settings_.scan;
  p.seed = settings_.scan.seed + r.index;  // each rescan its own noise
  // During the scan the sample drifts on, less what the feed-forward moves the stage by.
  slave::SimulatedAfmParameters inst = instrument_;
  for (std::size_t a = 0; a < 3; ++a) inst.stage.axes[a].drift_rate -= comp_v_[static_cast<Eigen::Index>(a)];
  r.result = slave::raster_scan(image, inst, p);
  r.seconds = r.result.seconds_simulated;
  // The picture takes the mean of trace and retrace: their lags (the z
  // loop's and the x servo's) are equal and opposite; not where the tip lost the surface.
  r.height = rescan_height(r.result, &r.tracked);
  r.height.title = "Height (z sensor, trace and retrace)";
  r.update = picture_.apply_rescan(r.height, w, t + r.seconds, &r.tracked);
  rescans_.push_back(std::move(r));
  return rescans_.back();
}

void RescanDriver::request(const imaging::ScanWindow& window, std::string reason) {
  queue_.push_back({window, std::move(reason)});
}

std::vector<RescanDriver::Request> RescanDriver::take_pending() {
  std::vector<Request> q;
  q.swap(queue_);
  if (state_ == State::kHolding) state_ = State::kIdle;  // asked to hold, never imaged
  return q;
}

const Rescan* RescanDriver::poll(const surface::HeightMap& substrate, const objects::Scene& world) {
  switch (state_) {
    case State::kIdle: {
      if (queue_.empty()) return nullptr;
      SessionCommand hold;
      hold.code = SessionCommandCode::kPause;
      if (!session_.post(hold)) return nullptr;  // the queue is full: next time
      hold_tick_ = session_.ticks();
      state_ = State::kHolding;
      return nullptr;
    }
    case State::kHolding: {
      const SessionSnapshot& s = session_.latest();
      if (!s.paused || s.tick <= hold_tick_) return nullptr;  // the hold is not in effect yet
      const Request q = queue_.front();
      queue_.erase(queue_.begin());
      const Rescan& r = rescanner_.rescan(substrate, world, q.window, s.t, q.reason);
      release_at_ = s.t + r.seconds;
      state_ = State::kScanning;
      return &r;
    }
    case State::kScanning: {
      if (session_.latest().t < release_at_) return nullptr;
      SessionCommand go;
      go.code = SessionCommandCode::kResume;
      go.value = rescanner_.settings().fade;
      if (!session_.post(go)) return nullptr;
      state_ = State::kIdle;
      return nullptr;
    }
  }
  return nullptr;
}

}  // namespace telenano::runtime
