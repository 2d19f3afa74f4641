// Timing statistics of the haptic loop, per component, like the paper's
// Table 1 (haptic loop 1 ms, graphics 31.5 ms, force calculation 6 us).
//
// Each component has a log-linear histogram of durations in nanoseconds: 32
// sub-bins per power of two, so a percentile read from it is within 1/32
// (3.1 %) of the true value, from 1 ns to about 18 minutes, in 1216 counters.
// The haptic thread is the only writer; record() is one relaxed load and store
// of a counter (no read-modify-write needed with a single writer), so it is
// real-time safe. Readers (GUI, bench, experiments) take percentiles at any
// time from another thread; a reading taken while the loop runs may lag the
// newest few samples but never sees torn values.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace telenano::runtime {

// A histogram's figures at one moment [ns].
struct DurationSummary {
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
  double mean = 0.0;
  std::uint64_t count = 0;
};

class DurationHistogram {
 public:
  static constexpr int kSubBits = 5;                                            // 32 sub-bins per octave
  static constexpr std::size_t kBins = (40 - kSubBits + 3) * (1u << kSubBits);  // up to 2^40 ns

  // Real-time (one writer thread): adds one duration [ns] (< 0 counts as 0).
  void record(std::int64_t ns) noexcept;
  // Any thread: number of durations recorded.
  std::uint64_t count() const noexcept { return count_.load(std::memory_order_relaxed); }
  // Any thread: the q-quantile (q in [0, 1]) [ns]: the upper edge of the bin holding
  // it, capped at the largest value seen; 0 when empty.
  double percentile(double q) const noexcept;
  double max() const noexcept { return static_cast<double>(max_.load(std::memory_order_relaxed)); }
  double mean() const noexcept;
  // Any thread: p50, p99, max, mean and count together.
  DurationSummary summary() const noexcept;
  // Not while the writer runs: forget everything.
  void reset() noexcept;

  // Bin of a duration and the bin's upper edge [ns] (exposed for tests).
  static std::size_t bin_of(std::uint64_t ns) noexcept;
  static std::uint64_t upper_edge(std::size_t bin) noexcept;

 private:
  std::array<std::atomic<std::uint64_t>, kBins> bins_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::uint64_t> max_{0};
  std::atomic<std::uint64_t> sum_{0};
};

// The components of one haptic tick, in the order they run.
enum class LoopComponent : std::uint8_t {
  kDeviceRead = 0,   // device.read: the master's position and buttons
  kControl = 1,      // the bilateral controller's step
  kSlaveStep = 2,    // slave.command + slave.step: stage, cantilever, tip-sample force (all substeps)
  kForceCalc = 3,    // one tip-sample force calculation inside the slave step (when the slave reports it)
  kDeviceWrite = 4,  // device.write_force
  kPublish = 5,      // snapshot, recorder push, deformation events
  kTick = 6,         // the whole tick, from wake-up to the end of kPublish
  kPeriodError = 7,  // |time between two tick starts - the period|
  kLateness = 8,     // tick start - its deadline (>= 0 with the spin wait)
};
inline constexpr std::size_t kLoopComponents = 9;
const char* to_string(LoopComponent c) noexcept;

struct LoopStats {
  std::array<DurationHistogram, kLoopComponents> histograms;
  std::atomic<std::uint64_t> ticks{0};
  std::atomic<std::uint64_t> missed{0};  // deadlines passed without a tick (a tick ran over a whole period)

  DurationHistogram& operator[](LoopComponent c) noexcept { return histograms[static_cast<std::size_t>(c)]; }
  const DurationHistogram& operator[](LoopComponent c) const noexcept {
    return histograms[static_cast<std::size_t>(c)];
  }
  void reset() noexcept;
};

}  // namespace telenano::runtime
