#include "telenano/net/master_rescans.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/net/rescan_validator.hpp"
#include "telenano/runtime/rescanner.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::net {

namespace {

const MasterRescanParams& checked(const MasterRescanParams& p) {
  validate(p);
  return p;
}

const char* status_of(std::uint8_t status) noexcept {
  return status <= static_cast<std::uint8_t>(RescanVerdict::kFailed) ? to_string(static_cast<RescanVerdict>(status))
                                                                     : "unknown";
}

// `w` less `d` (x, y), kept on a scan of xreal x yreal [m]; an empty window
// (the station's default) as it is.
imaging::ScanWindow shifted_inside(const imaging::ScanWindow& w, const Vec3& d, double xreal, double yreal) {
  if (!(w.width > 0.0 && w.height > 0.0)) return w;
  imaging::ScanWindow out = w;
  out.x0 = std::clamp(w.x0 - d.x(), 0.0, std::max(0.0, xreal - w.width));
  out.y0 = std::clamp(w.y0 - d.y(), 0.0, std::max(0.0, yreal - w.height));
  return out;
}

bool same_length(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

}  // namespace

surface::HeightMap load_station_scan(const StationConfigMessage& sc, const std::string& local, std::string* format) {
  runtime::StackConfig c;
  c.surface = local.empty() ? sc.surface : local;
  c.channel = sc.surface_channel;
  surface::HeightMap scan = runtime::load_stack_scan(c, format);
  if (scan.xres != sc.scan_xres || scan.yres != sc.scan_yres || !same_length(scan.xreal, sc.scan_xreal) ||
      !same_length(scan.yreal, sc.scan_yreal))
    throw Error(
        fmt::format("the scan read for the view, {}, is {} x {} px, {:.6g} x {:.6g} um; the slave station's "
                    "({}) is {} x {} px, {:.6g} x {:.6g} um: give --view-surface a copy of the station's scan",
                    c.surface, scan.xres, scan.yres, 1e6 * scan.xreal, 1e6 * scan.yreal, sc.surface, sc.scan_xres,
                    sc.scan_yres, 1e6 * sc.scan_xreal, 1e6 * sc.scan_yreal));
  return scan;
}

void validate(const MasterRescanParams& p) {
  if (p.px < 8 || p.px > 512) throw InvalidParameter("rescan.px", static_cast<double>(p.px), "must be 8 .. 512");
  require_positive("rescan.line_rate", p.line_rate);
  require_positive("rescan.size", p.size);
  require_non_negative("rescan.fade", p.fade);
  require_positive("rescan.timeout", p.timeout);
  require_positive("rescan.quiet", p.quiet);
  require_non_negative("--rescan-every", p.every);
  require_finite("--rescan-at", p.reference);
  if (p.compensate_drift && p.every <= 0.0)
    throw InvalidParameter("--compensate-drift", "on", "needs reference rescans (--rescan-every and --rescan-at)");
}

MasterRescans::MasterRescans(Domain& domain, RemoteSlave& remote, const surface::HeightMap& scan,
                             const objects::Scene& scene, const MasterRescanParams& params)
    : remote_(remote),
      params_(checked(params)),
      xreal_(scan.xreal),
      yreal_(scan.yreal),
      requests_(domain),
      results_(domain),
      picture_(scan, scene, 0.0, params.picture),
      drift_(params.estimator),
      next_reference_(params.every),
      counted_(scene) {}

std::uint64_t MasterRescans::request(const imaging::ScanWindow& window, std::string reason) {
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.push_back({++next_id_, window, std::move(reason)});
  return next_id_;
}

imaging::ScanWindow MasterRescans::window_around(double x, double y, double size) const {
  return runtime::window_around(x, y, size > 0.0 ? size : params_.size, xreal_, yreal_);
}

void MasterRescans::follow_objects(double t) {
  const std::uint64_t changes = remote_.objects_changes();
  if (changes == objects_seen_) return;
  objects_seen_ = changes;
  const objects::Scene now = remote_.objects();
  // Motion a rescan can see: half its pixel [m].
  const double step = 0.5 * params_.size / static_cast<double>(params_.px);
  auto grow = [&](const Vec3& p, double r) {
    const Vec3 lo = p - Vec3::Constant(r), hi = p + Vec3::Constant(r);
    box_min_ = moved_ ? box_min_.cwiseMin(lo) : lo;
    box_max_ = moved_ ? box_max_.cwiseMax(hi) : hi;
    moved_ = true;
    last_motion_ = t;
  };
  if (now.spheres.size() != counted_.spheres.size() || now.rods.size() != counted_.rods.size()) {
    // Objects came or went (a rod broke): all of them old and new changed the world.
    for (const objects::Scene* sc : std::initializer_list<const objects::Scene*>{&counted_, &now}) {
      for (const objects::Sphere& s : sc->spheres) grow(s.centre_S, s.radius);
      for (const objects::Rod& r : sc->rods) {
        grow(r.end0_S, r.radius);
        grow(r.end1_S, r.radius);
      }
    }
    counted_ = now;
    return;
  }
  for (std::size_t i = 0; i < now.spheres.size(); ++i) {
    objects::Sphere& old = counted_.spheres[i];
    const objects::Sphere& s = now.spheres[i];
    if ((s.centre_S - old.centre_S).norm() <= step) continue;
    grow(old.centre_S, old.radius);
    grow(s.centre_S, s.radius);
    old = s;
  }
  for (std::size_t i = 0; i < now.rods.size(); ++i) {
    objects::Rod& old = counted_.rods[i];
    const objects::Rod& r = now.rods[i];
    if (std::max((r.end0_S - old.end0_S).norm(), (r.end1_S - old.end1_S).norm()) <= step) continue;
    for (const objects::Rod* p : std::initializer_list<const objects::Rod*>{&old, &r}) {
      grow(p->end0_S, p->radius);
      grow(p->end1_S, p->radius);
    }
    old = r;
  }
}

void MasterRescans::finish(const runtime::SessionSnapshot& s, MasterRescan r) {
  r.held_s = s.t - requested_t_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    r.index = done_.size() + 1;
    done_.push_back(std::move(r));
  }
  state_ = State::kReleasing;
}

void MasterRescans::set_params(const MasterRescanParams& params) {
  validate(params);
  const bool moved = params.reference.head<2>() != params_.reference.head<2>();
  const bool stopped = params_.compensate_drift && !params.compensate_drift;
  const imaging::DriftEstimatorParameters estimator = params_.estimator;
  const imaging::PictureParameters picture = params_.picture;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    params_ = params;
    params_.estimator = estimator;
    params_.picture = picture;
    // Another feature: its images do not register against the old one's.
    if (moved) drift_.reset();
  }
  reschedule_ = true;
  if (stopped) zero_feed_forward_ = true;
}

void MasterRescans::set_in_flight(std::optional<MasterRescanInFlight> f) {
  std::lock_guard<std::mutex> lock(mutex_);
  in_flight_ = std::move(f);
}

void MasterRescans::poll(runtime::Session& session, const runtime::SessionSnapshot& s) {
  if (reschedule_) {
    next_reference_ = s.t + params_.every;
    reschedule_ = false;
  }
  if (zero_feed_forward_) {
    // The stage back to the operator's positions (the session holds the
    // last feed-forward until told otherwise).
    runtime::SessionCommand ff;
    ff.code = runtime::SessionCommandCode::kDriftFeedForward;
    ff.value = s.t;
    feed_forward_ = ff;
    feed_forward_posted_ = false;
    zero_feed_forward_ = false;
  }
  follow_objects(s.t);
  if (moved_ && !params_.after_push) {
    // Without rescans after pushes the picture still learns where it went stale.
    std::lock_guard<std::mutex> lock(mutex_);
    picture_.mark_changed(box_min_.x(), box_min_.y(), box_max_.x(), box_max_.y());
    moved_ = false;
  }
  if (moved_ && s.t > last_motion_ + params_.quiet && !busy()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      picture_.mark_changed(box_min_.x(), box_min_.y(), box_max_.x(), box_max_.y());
    }
    // The window over all that moved (at least the params' size).
    const double size = std::max({params_.size, box_max_.x() - box_min_.x(), box_max_.y() - box_min_.y()});
    const Vec3 c = 0.5 * (box_min_ + box_max_);
    (void)request(window_around(c.x(), c.y(), size), "after push");
    moved_ = false;
  }
  if (params_.every > 0.0 && s.t >= next_reference_ && !busy()) {
    (void)request(window_around(params_.reference.x(), params_.reference.y()), "reference");
    next_reference_ = s.t + params_.every;
  }
  if (feed_forward_ && !feed_forward_posted_) feed_forward_posted_ = session.post(*feed_forward_);  // full: next time
  switch (state_.load()) {
    case State::kIdle: {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (queue_.empty()) return;
        current_ = queue_.front();
      }
      runtime::SessionCommand hold;
      hold.code = runtime::SessionCommandCode::kPause;
      if (!session.post(hold)) return;  // the queue is full: next time
      {
        std::lock_guard<std::mutex> lock(mutex_);
        queue_.pop_front();
      }
      hold_tick_ = s.tick;
      requested_t_ = s.t;
      state_ = State::kPausing;
      set_in_flight(MasterRescanInFlight{current_.reason, current_.window, false, 0.0});
      return;
    }
    case State::kPausing: {
      if (!s.paused || s.tick <= hold_tick_) return;  // the hold is not in effect yet
      // The window on the station's stage: S less the feed-forward (kept
      // on the scan; the shift is what the window was actually moved by).
      const Vec3 d = feed_forward_ && feed_forward_posted_ ? runtime::DriftTracker::feed_forward_at(*feed_forward_, s.t)
                                                           : Vec3::Zero();
      const imaging::ScanWindow sent = shifted_inside(current_.window, d, xreal_, yreal_);
      current_shift_ = Vec3(current_.window.x0 - sent.x0, current_.window.y0 - sent.y0, d.z());
      RescanRequestMessage m;
      m.header = make_header(kSampleFrame);
      m.session = remote_.session();
      m.id = current_.id;
      m.x0 = sent.x0;
      m.y0 = sent.y0;
      m.width = sent.width;
      m.height = sent.height;
      m.px = params_.px;
      m.line_rate = params_.line_rate;
      m.reason = current_.reason;
      const double length = rescan_seconds(m.px, m.width, m.height, m.line_rate);
      const double scan_end = s.t + (std::isfinite(length) ? length : 0.0);
      deadline_ = scan_end + params_.timeout;
      state_ = State::kWaiting;
      set_in_flight(MasterRescanInFlight{current_.reason, current_.window, true, scan_end});
      if (!requests_.write(m)) deadline_ = s.t;  // DDS refused it: released at once, as a timeout
      return;
    }
    case State::kWaiting: {
      RescanResultMessage m;
      while (results_.take(m)) {
        if (m.master_session != remote_.session() || m.id != current_.id) {
          std::lock_guard<std::mutex> lock(mutex_);
          ++foreign_;
          continue;
        }
        MasterRescan r;
        r.id = m.id;
        r.reason = current_.reason;
        r.window = current_.window;
        r.requested_t = requested_t_;
        r.t_start = m.t_start;
        r.seconds = m.seconds;
        if (m.status != 0) {
          r.status = status_of(m.status);
        } else if (!valid_rescan_image(m, xreal_, yreal_)) {
          r.status = "invalid image";
        } else {
          r.status = "done";
          // Back in S: the window and the heights plus the shift it was sent with.
          r.window = rescan_window(m);
          r.window.x0 += current_shift_.x();
          r.window.y0 += current_shift_.y();
          r.shift = current_shift_;
          r.xres = m.xres;
          r.yres = m.yres;
          std::vector<std::uint8_t> tracked;
          surface::HeightMap image = rescan_image(m, &tracked);
          for (auto& v : image.data) v = static_cast<surface::Sample>(v + current_shift_.z());
          {
            std::lock_guard<std::mutex> lock(mutex_);
            r.update = picture_.apply_rescan(image, r.window, s.t, &tracked);
          }
          // The station answers as its scan ends: its middle was half its
          // length before, on the master's clock.
          if (r.reason == "reference") measure_drift(image, s.t - 0.5 * m.seconds, current_shift_, s.t);
          r.height = std::make_shared<const surface::HeightMap>(std::move(image));
        }
        finish(s, std::move(r));
        break;
      }
      if (state_ == State::kWaiting && s.t > deadline_) {
        MasterRescan r;
        r.id = current_.id;
        r.reason = current_.reason;
        r.window = current_.window;
        r.requested_t = requested_t_;
        r.status = "timeout";
        finish(s, std::move(r));
      }
      if (state_ != State::kReleasing) return;
      [[fallthrough]];
    }
    case State::kReleasing: {
      runtime::SessionCommand go;
      go.code = runtime::SessionCommandCode::kResume;
      go.value = params_.fade;
      if (!session.post(go)) return;
      state_ = State::kIdle;
      set_in_flight(std::nullopt);
      return;
    }
  }
}

void MasterRescans::measure_drift(const surface::HeightMap& height, double mid, const Vec3& shift, double now) {
  std::optional<runtime::SessionCommand> ff;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ff = drift_.add(height, mid, shift, now, params_.compensate_drift);
  }
  if (!ff) return;
  feed_forward_ = ff;
  feed_forward_posted_ = false;  // posted by poll(), which has the session
}

imaging::DriftEstimator MasterRescans::drift() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return drift_.estimator();
}

std::size_t MasterRescans::failed_registrations() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return drift_.failed_registrations();
}

std::vector<MasterRescan> MasterRescans::rescans() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

std::size_t MasterRescans::count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_.size();
}

std::vector<MasterRescan> MasterRescans::rescans_from(std::size_t first) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {done_.begin() + static_cast<std::ptrdiff_t>(std::min(first, done_.size())), done_.end()};
}

imaging::Picture MasterRescans::picture() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return picture_;
}

std::optional<imaging::Picture> MasterRescans::picture_unless(std::size_t version) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (picture_.version() == version) return std::nullopt;
  return picture_;
}

std::optional<MasterRescanInFlight> MasterRescans::in_flight() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return in_flight_;
}

bool MasterRescans::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_ != State::kIdle || !queue_.empty();
}

std::uint64_t MasterRescans::foreign_results() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return foreign_;
}

}  // namespace telenano::net
