#include "station_rescans.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

namespace telenano::net {

namespace {

RescanLimits limits_of(const surface::HeightMap& scan) {
  RescanLimits l;
  l.scan_xreal = scan.xreal;
  l.scan_yreal = scan.yreal;
  return l;
}

// Refusals logged on stderr, the first few of each run: a flood is counted, not printed.
constexpr std::uint64_t kLoggedRefusals = 20;

}  // namespace

StationRescans::StationRescans(Domain& domain, const slave::SimulatedAfmParameters& instrument,
                               const surface::HeightMap& scan, const objects::Scene& scene, std::uint64_t session,
                               double period)
    : scan_(scan),
      session_(session),
      period_(period),
      rescanner_(instrument, scan, scene),
      validator_(limits_of(scan)),
      requests_(domain),
      results_(domain) {}

void StationRescans::refuse(const RescanRequestMessage& m, RescanVerdict v) noexcept {
  if (validator_.counts().refused() + failed_.load(std::memory_order_relaxed) <= kLoggedRefusals)
    std::fprintf(stderr, "slave station: rescan request %llu refused: %s\n", static_cast<unsigned long long>(m.id),
                 to_string(v));
  try {
    RescanResultMessage r;
    r.header = make_header(kSampleFrame);
    r.session = session_;
    r.master_session = m.session;
    r.id = m.id;
    r.status = static_cast<std::uint8_t>(v);
    (void)results_.write(r);
  } catch (const std::exception&) {
    // Out of memory for the answer: the master's own timeout releases it.
  }
}

void StationRescans::image(const RescanRequestMessage& q, std::uint64_t since, const objects::Scene& world) noexcept {
  const double t = static_cast<double>(since) * period_;  // the station's loop time [s]
  try {
    rescanner_.set_raster(q.px, q.line_rate);
    const runtime::Rescan& r = rescanner_.rescan(scan_, world, {q.x0, q.y0, q.width, q.height}, t, q.reason);
    const surface::HeightMap& h = r.height;
    result_ = {};
    result_.session = session_;
    result_.master_session = q.session;
    result_.id = q.id;
    result_.status = static_cast<std::uint8_t>(RescanVerdict::kDone);
    result_.index = static_cast<std::uint32_t>(r.index);
    result_.x0 = r.window.x0;
    result_.y0 = r.window.y0;
    result_.width = r.window.width;
    result_.height = r.window.height;
    result_.t_start = r.t_start;
    result_.seconds = r.seconds;
    result_.xres = static_cast<std::uint32_t>(h.xres);
    result_.yres = static_cast<std::uint32_t>(h.yres);
    result_.heights.assign(h.data.begin(), h.data.end());
    // No height where the tip had lost the surface on both lines (the wire's NaN).
    for (std::size_t i = 0; i < r.tracked.size(); ++i)
      if (r.tracked[i] == 0) result_.heights[i] = std::numeric_limits<float>::quiet_NaN();
    result_.detected = static_cast<std::uint32_t>(r.update.detected);
    result_.moved = static_cast<std::uint32_t>(r.update.moved);
    result_.appeared = static_cast<std::uint32_t>(r.update.appeared);
    result_.vanished = static_cast<std::uint32_t>(r.update.vanished);
    result_.largest_move = r.update.largest_move;
    // The hold lasts as long as the scan would have on the instrument.
    release_tick_ = since + static_cast<std::uint64_t>(std::ceil(r.seconds / period_ - 1e-9));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slave station: rescan %llu failed: %s\n", static_cast<unsigned long long>(q.id), e.what());
    failed_.fetch_add(1, std::memory_order_relaxed);
    result_ = {};
    result_.session = session_;
    result_.master_session = q.session;
    result_.id = q.id;
    result_.status = static_cast<std::uint8_t>(RescanVerdict::kFailed);
    release_tick_ = since;
  }
}

void StationRescans::poll(RescanHold& hold, std::uint64_t ticks, std::uint64_t followed,
                          const std::function<objects::Scene()>& world) noexcept {
  RescanRequestMessage m;
  while (requests_.take(m)) {
    const RescanVerdict v = validator_.check(m, followed, queue_.size() + (state_ == State::kIdle ? 0 : 1));
    if (v != RescanVerdict::kDone) {
      refuse(m, v);
      continue;
    }
    try {
      queue_.push_back(m);
    } catch (const std::exception&) {
      refuse(m, RescanVerdict::kBusy);
    }
  }
  switch (state_) {
    case State::kIdle:
      if (queue_.empty() || hold.since.load(std::memory_order_acquire) != 0) return;
      asked_at_ = ticks;
      hold.wanted.store(true, std::memory_order_release);
      state_ = State::kHolding;
      return;
    case State::kHolding: {
      // The loop stores the tick count of the hold's first tick, after that
      // tick's object changes were queued: the world below includes them.
      const std::uint64_t since = hold.since.load(std::memory_order_acquire);
      if (since <= asked_at_) return;
      held_since_ = since;
      try {
        image(queue_.front(), since, world());
      } catch (const std::exception&) {
        failed_.fetch_add(1, std::memory_order_relaxed);
        release_tick_ = since;  // no world to image: release at once, refused
        result_ = {};
        result_.status = static_cast<std::uint8_t>(RescanVerdict::kFailed);
      }
      state_ = State::kScanning;
      return;
    }
    case State::kScanning:
      if (ticks < release_tick_) return;
      hold.wanted.store(false, std::memory_order_release);
      held_ticks_.fetch_add(ticks - held_since_, std::memory_order_relaxed);
      if (result_.status == static_cast<std::uint8_t>(RescanVerdict::kDone)) {
        result_.header = make_header(kSampleFrame);
        if (results_.write(result_)) done_.fetch_add(1, std::memory_order_relaxed);
      } else {
        refuse(queue_.front(), RescanVerdict::kFailed);
      }
      queue_.pop_front();
      state_ = State::kReleasing;
      return;
    case State::kReleasing:
      // The next hold starts from a loop that has let go of this one.
      if (hold.since.load(std::memory_order_acquire) == 0) state_ = State::kIdle;
      return;
  }
}

StationRescanCounts StationRescans::counts() const noexcept {
  StationRescanCounts c;
  c.requests = validator_.counts();
  c.done = done_.load(std::memory_order_relaxed);
  c.failed = failed_.load(std::memory_order_relaxed);
  c.held_ticks = held_ticks_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace telenano::net
