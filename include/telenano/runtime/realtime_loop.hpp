// The thread of a real-time periodic loop, shared by the haptic Session and
// the slave station: SCHED_FIFO and CPU pinning when asked for, ticks on
// absolute deadlines (periodic_loop.hpp: sleep until the spin margin before
// each deadline, spin the rest), the stop after a duration of loop time, and
// the count of heap allocations the ticks made (core/alloc_guard.hpp).
// docs/runtime.md describes the loop.
//
// Threads: start(), stop() and join() from one control thread; the tick runs
// on the loop thread; request_stop() and the accessors from any thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>

#include "telenano/runtime/loop_stats.hpp"

namespace telenano::runtime {

inline constexpr int kLastCpu = -2;    // pin to the highest-numbered CPU the process may use
inline constexpr int kNoPinning = -1;  // leave the thread where the scheduler puts it

struct RealtimeLoopParams {
  double rate_hz = 1000.0;      // ticks per second [Hz], > 0
  bool realtime = true;         // ask for SCHED_FIFO at `priority` (granted to root or CAP_SYS_NICE)
  int priority = 80;            // SCHED_FIFO priority, 1..99
  int cpu = kNoPinning;         // with `realtime`: a CPU number, kLastCpu or kNoPinning
  double spin_margin = 200e-6;  // spin this long before each deadline [s], >= 0
  double duration = 0.0;        // stop after this much loop time [s]; 0: until stopped or the tick says so
};

class RealtimeLoop {
 public:
  // One tick, on the loop thread; false ends the loop. It must be real-time
  // safe (no allocation, lock or system call): the loop counts what it allocates.
  using Tick = std::function<bool()>;

  RealtimeLoop() = default;
  ~RealtimeLoop();  // stops the thread
  RealtimeLoop(const RealtimeLoop&) = delete;
  RealtimeLoop& operator=(const RealtimeLoop&) = delete;

  // Setup: starts the loop thread, recording its timing into `stats` (which
  // outlives the loop). `ticks_before` are the ticks its owner already ran by
  // hand: they count towards `duration`. Throws InvalidParameter naming
  // "rate_hz", "spin_margin" or "duration", Error when the loop is running.
  void start(const RealtimeLoopParams& params, LoopStats& stats, std::uint64_t ticks_before, Tick tick);
  // Any thread: the loop ends before its next tick. Returns at once.
  void request_stop() noexcept;
  // Setup: request_stop() and join(). Safe to call twice, or before start().
  void stop() noexcept;
  // Setup: blocks until the loop has ended (duration, the tick, a stop request).
  void join() noexcept;

  bool running() const noexcept { return running_.load(std::memory_order_acquire); }
  // Setup (the thread that calls start): started and not joined yet.
  bool active() const noexcept { return running() || thread_.joinable(); }
  // Whether the loop thread got SCHED_FIFO.
  bool realtime_granted() const noexcept { return realtime_granted_.load(std::memory_order_relaxed); }
  // The CPU the loop thread was pinned to, -1 when it was not.
  int pinned_cpu() const noexcept { return pinned_cpu_.load(std::memory_order_relaxed); }
  // Heap allocations made on the loop thread inside its ticks (counted only
  // when the test allocation hook is linked).
  std::uint64_t allocations() const noexcept { return allocations_.load(std::memory_order_relaxed); }

 private:
  void run() noexcept;

  RealtimeLoopParams params_;
  LoopStats* stats_ = nullptr;
  std::uint64_t ticks_before_ = 0;
  Tick tick_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> realtime_granted_{false};
  std::atomic<int> pinned_cpu_{-1};
  std::atomic<std::uint64_t> allocations_{0};
};

}  // namespace telenano::runtime
