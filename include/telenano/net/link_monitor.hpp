// What one side of a link sees of it: the messages that arrived from the
// peer (losses from gaps in their sequence numbers, late arrivals, time gaps,
// link losses and reconnections) and the round trips measured from the
// echoes (messages.hpp, LinkStamp).
//
// Written by the network threads (the receive callback and the periodic
// check), read from any thread. Counters are relaxed atomics; the round-trip
// histogram has one writer, the receive callback. Nothing here is called
// from a real-time loop.
#pragma once

#include <atomic>
#include <cstdint>

#include "telenano/net/refusals.hpp"
#include "telenano/runtime/loop_stats.hpp"

namespace telenano::net {

class Domain;

struct LinkParams {
  double timeout = 20e-3;  // nothing from the peer for this long: the link is lost [s], > 0
  double gap = 3e-3;       // an arrival this long after the previous one counts as a gap [s], in (0, timeout]
};

// Throws InvalidParameter naming "link_timeout" or "link_gap".
void validate(const LinkParams& params);

// A copy of the statistics at one moment.
struct LinkSnapshot {
  std::uint64_t sent = 0;           // messages written to the peer
  std::uint64_t received = 0;       // messages that arrived from the peer
  std::uint64_t lost = 0;           // sequence numbers that never arrived
  std::uint64_t late = 0;           // arrivals older than one already seen (reordered or repeated)
  std::uint64_t gaps = 0;           // arrivals more than `gap` after the previous one
  std::uint64_t link_losses = 0;    // times nothing arrived for `timeout` (unannounced)
  std::uint64_t closes = 0;         // times the peer announced its end and then went quiet
  std::uint64_t reconnects = 0;     // times messages came back after a link loss
  std::uint64_t peer_sessions = 0;  // peer runs seen (a restarted peer is a new one)
  double max_gap = 0.0;             // longest time between two arrivals [s]
  bool up = false;                  // a message arrived within `timeout`
  std::uint64_t rtt_count = 0;      // round trips measured
  double rtt_p50 = 0.0;             // [s]
  double rtt_p99 = 0.0;             // [s]
  double rtt_max = 0.0;             // [s]
  RefusalCounts refusals;           // DDS Security: the participants this side refused and admitted
};

class LinkMonitor {
 public:
  // Throws InvalidParameter (validate()).
  explicit LinkMonitor(const LinkParams& params);
  LinkMonitor(const LinkMonitor&) = delete;
  LinkMonitor& operator=(const LinkMonitor&) = delete;

  // Receive callback: a message of the peer's run `session` with sequence
  // number `seq` arrived at `now_ns` (this side's monotonic clock). A new
  // session restarts the sequence count without counting losses.
  void on_receive(std::uint64_t session, std::uint64_t seq, std::int64_t now_ns) noexcept;
  // Receive callback: a round trip of `ns` [ns] (the echo minus the peer's dwell).
  void on_round_trip(std::int64_t ns) noexcept;
  // Writer side: one message written.
  void on_sent() noexcept { sent_.fetch_add(1, std::memory_order_relaxed); }
  // Network thread, at least every few milliseconds: declares the link lost
  // when nothing arrived for `timeout`. Returns whether the link is up.
  bool check(std::int64_t now_ns) noexcept;
  // Any network thread: the peer announced its end (or this side ends): the
  // next silence is counted as a close, not as a link loss.
  void expect_end() noexcept { ending_.store(true, std::memory_order_release); }
  // Setup: the snapshots carry the refusals of this side's secure domain.
  void count_refusals_of(const Domain& domain) noexcept { refusals_of_ = &domain; }

  // Any thread.
  LinkSnapshot snapshot() const noexcept;
  bool up() const noexcept { return up_.load(std::memory_order_acquire); }
  // Monotonic time of the last arrival [ns]; 0 before the first.
  std::int64_t last_arrival_ns() const noexcept { return last_arrival_.load(std::memory_order_acquire); }
  const runtime::DurationHistogram& rtt() const noexcept { return rtt_; }
  const LinkParams& params() const noexcept { return params_; }

 private:
  LinkParams params_;
  std::int64_t timeout_ns_ = 0;
  std::int64_t gap_ns_ = 0;
  // Receive-callback state.
  std::uint64_t session_ = 0;
  std::uint64_t last_seq_ = 0;
  // Shared.
  std::atomic<std::int64_t> last_arrival_{0};
  std::atomic<bool> up_{false};
  std::atomic<bool> ending_{false};
  std::atomic<std::uint64_t> sent_{0}, received_{0}, lost_{0}, late_{0}, gaps_{0}, link_losses_{0}, closes_{0},
      reconnects_{0}, peer_sessions_{0};
  std::atomic<std::int64_t> max_gap_ns_{0};
  runtime::DurationHistogram rtt_;
  const Domain* refusals_of_ = nullptr;
};

}  // namespace telenano::net
