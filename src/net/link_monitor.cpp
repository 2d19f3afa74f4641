#include "telenano/net/link_monitor.hpp"

#include <cmath>
#include <cstdint>

#include "telenano/core/error.hpp"
#include "telenano/net/domain.hpp"

namespace telenano::net {

void validate(const LinkParams& p) {
  if (!(std::isfinite(p.timeout) && p.timeout > 0.0 && p.timeout <= 10.0))
    throw InvalidParameter("link_timeout", p.timeout, "must be in (0, 10] s");
  if (!(std::isfinite(p.gap) && p.gap > 0.0 && p.gap <= p.timeout))
    throw InvalidParameter("link_gap", p.gap, "must be in (0, link_timeout] s");
}

namespace {
const LinkParams& checked(const LinkParams& p) {
  validate(p);
  return p;
}
std::int64_t to_ns(double s) { return std::llround(s * 1e9); }
}  // namespace

LinkMonitor::LinkMonitor(const LinkParams& params)
    : params_(checked(params)), timeout_ns_(to_ns(params.timeout)), gap_ns_(to_ns(params.gap)) {}

void LinkMonitor::on_receive(std::uint64_t session, std::uint64_t seq, std::int64_t now_ns) noexcept {
  received_.fetch_add(1, std::memory_order_relaxed);
  if (session != session_) {
    session_ = session;
    last_seq_ = seq;
    peer_sessions_.fetch_add(1, std::memory_order_relaxed);
    ending_.store(false, std::memory_order_release);
  } else if (seq > last_seq_) {
    lost_.fetch_add(seq - last_seq_ - 1, std::memory_order_relaxed);
    last_seq_ = seq;
  } else {
    late_.fetch_add(1, std::memory_order_relaxed);
  }
  const std::int64_t previous = last_arrival_.exchange(now_ns, std::memory_order_acq_rel);
  if (previous != 0) {
    const std::int64_t dt = now_ns - previous;
    if (dt > gap_ns_) gaps_.fetch_add(1, std::memory_order_relaxed);
    if (dt > max_gap_ns_.load(std::memory_order_relaxed)) max_gap_ns_.store(dt, std::memory_order_relaxed);
  }
  if (!up_.exchange(true, std::memory_order_acq_rel) && previous != 0)
    reconnects_.fetch_add(1, std::memory_order_relaxed);
}

void LinkMonitor::on_round_trip(std::int64_t ns) noexcept { rtt_.record(ns); }

bool LinkMonitor::check(std::int64_t now_ns) noexcept {
  const std::int64_t last = last_arrival_.load(std::memory_order_acquire);
  if (last != 0 && now_ns - last > timeout_ns_) {
    bool expected = true;
    if (up_.compare_exchange_strong(expected, false, std::memory_order_acq_rel))
      (ending_.exchange(false, std::memory_order_acq_rel) ? closes_ : link_losses_)
          .fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  return up_.load(std::memory_order_acquire);
}

LinkSnapshot LinkMonitor::snapshot() const noexcept {
  LinkSnapshot s;
  s.sent = sent_.load(std::memory_order_relaxed);
  s.received = received_.load(std::memory_order_relaxed);
  s.lost = lost_.load(std::memory_order_relaxed);
  s.late = late_.load(std::memory_order_relaxed);
  s.gaps = gaps_.load(std::memory_order_relaxed);
  s.link_losses = link_losses_.load(std::memory_order_relaxed);
  s.closes = closes_.load(std::memory_order_relaxed);
  s.reconnects = reconnects_.load(std::memory_order_relaxed);
  s.peer_sessions = peer_sessions_.load(std::memory_order_relaxed);
  s.max_gap = 1e-9 * static_cast<double>(max_gap_ns_.load(std::memory_order_relaxed));
  s.up = up_.load(std::memory_order_acquire);
  s.rtt_count = rtt_.count();
  s.rtt_p50 = 1e-9 * rtt_.percentile(0.50);
  s.rtt_p99 = 1e-9 * rtt_.percentile(0.99);
  s.rtt_max = 1e-9 * rtt_.max();
  if (refusals_of_ != nullptr) s.refusals = refusals_of_->refusals();
  return s;
}

}  // namespace telenano::net
