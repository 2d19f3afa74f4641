// The haptic loop timed as `telenano bench loop` times it: the whole tick
// (scripted device -> bilateral controller -> simulated AFM on the synthetic
// Fig. 5 surface -> device) run by the Session's real-time thread, through
// one approach-retract (approach_retract_for), with its period error, missed
// deadlines and the time of each component. Setup code: it builds a
// TeleopStack and blocks for the run's length.
#pragma once

#include <array>
#include <cstdint>

#include "telenano/runtime/loop_stats.hpp"
#include "telenano/runtime/session.hpp"

namespace telenano::runtime {

struct LoopBenchParams {
  double rate_hz = 1000.0;               // [Hz]
  double seconds = 5.0;                  // loop time [s]
  double spin_margin = kAutoSpinMargin;  // [s]; ignored when sleep_only
  int cpu = kLastCpu;                    // as SessionParams::cpu
  bool realtime = true;                  // SCHED_FIFO and locked memory when allowed
  bool sleep_only = false;               // wait by clock_nanosleep alone (no spin): the baseline
};

struct LoopBenchResult {
  std::array<DurationSummary, kLoopComponents> components{};  // by LoopComponent [ns]
  std::uint64_t ticks = 0;
  std::uint64_t missed = 0;
  bool realtime = false;     // SCHED_FIFO granted
  int cpu = -1;              // the CPU the thread was pinned to, -1: none
  double spin_margin = 0.0;  // in use [s]

  const DurationSummary& operator[](LoopComponent c) const noexcept { return components[static_cast<std::size_t>(c)]; }
};

// Throws what TeleopStack throws for the parameters.
LoopBenchResult run_loop_bench(const LoopBenchParams& params);

}  // namespace telenano::runtime
