// The timing of a real-time loop, which RealtimeLoop (realtime_loop.hpp)
// runs for the haptic Session and the slave station: ticks on absolute deadlines one period apart, each waited for by
// sleeping until `margin` before it and spinning the rest
// (core/realtime.hpp), with the lateness and period error of every tick in
// `stats` (LoopComponent::kLateness, kPeriodError). A tick that ends more than
// a whole period late skips the deadlines it missed (counted in
// stats.missed): the loop never catches up with a burst of short ticks.
//
// Real-time safe when `running` and `tick` are: no allocation, no lock, no
// system call but the clock and the sleep.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdlib>

#include "telenano/core/realtime.hpp"
#include "telenano/runtime/loop_stats.hpp"

namespace telenano::runtime {

// Runs while running() is true before a wait; tick() returns false to end the loop.
template <class Running, class Tick>
void run_periodic(std::chrono::nanoseconds period, std::chrono::nanoseconds margin, LoopStats& stats, Running&& running,
                  Tick&& tick) noexcept {
  const auto ns_between = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count();
  };
  Clock::time_point deadline = Clock::now() + period;
  Clock::time_point last_start{};
  bool first = true;
  while (running()) {
    sleep_until_then_spin(deadline, margin);
    const Clock::time_point start = Clock::now();
    stats[LoopComponent::kLateness].record(ns_between(deadline, start));
    if (!first) stats[LoopComponent::kPeriodError].record(std::llabs(ns_between(last_start, start) - period.count()));
    first = false;
    last_start = start;

    const bool more = tick();

    deadline += period;
    const Clock::time_point end = Clock::now();
    if (end >= deadline + period) {
      const auto skipped = (end - deadline) / period;
      deadline += skipped * period;
      stats.missed.store(stats.missed.load(std::memory_order_relaxed) + static_cast<std::uint64_t>(skipped),
                         std::memory_order_relaxed);
    }
    if (!more) break;
  }
}

}  // namespace telenano::runtime
