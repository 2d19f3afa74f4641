#include "telenano/runtime/loop_stats.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace telenano::runtime {

namespace {
constexpr std::uint64_t kSub = 1u << DurationHistogram::kSubBits;
}

std::size_t DurationHistogram::bin_of(std::uint64_t ns) noexcept {
  // Below 2 kSub every nanosecond has its own bin; above, an octave
  // [2^e, 2^(e+1)) is cut into kSub equal bins.
  if (ns < 2 * kSub) return static_cast<std::size_t>(ns);
  const int e = static_cast<int>(std::bit_width(ns)) - 1;   // >= kSubBits + 1
  const std::uint64_t sub = (ns >> (e - kSubBits)) - kSub;  // in [0, kSub)
  const std::size_t bin = static_cast<std::size_t>((e - kSubBits + 1) * kSub + sub);
  return std::min(bin, kBins - 1);
}

std::uint64_t DurationHistogram::upper_edge(std::size_t bin) noexcept {
  if (bin < 2 * kSub) return bin;
  const std::uint64_t e = bin / kSub + kSubBits - 1;
  const std::uint64_t sub = bin % kSub;
  return ((kSub + sub + 1) << (e - kSubBits)) - 1;
}

void DurationHistogram::record(std::int64_t ns) noexcept {
  const std::uint64_t v = ns > 0 ? static_cast<std::uint64_t>(ns) : 0;
  auto& b = bins_[bin_of(v)];
  b.store(b.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  sum_.store(sum_.load(std::memory_order_relaxed) + v, std::memory_order_relaxed);
  if (v > max_.load(std::memory_order_relaxed)) max_.store(v, std::memory_order_relaxed);
  count_.store(count_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
}

double DurationHistogram::percentile(double q) const noexcept {
  const std::uint64_t n = count_.load(std::memory_order_acquire);
  if (n == 0 || !std::isfinite(q)) return 0.0;
  q = std::clamp(q, 0.0, 1.0);
  // The rank of the quantile (nearest-rank definition), at least the first.
  const auto rank = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(n))));
  std::uint64_t seen = 0;
  const std::uint64_t top = max_.load(std::memory_order_relaxed);
  for (std::size_t i = 0; i < kBins; ++i) {
    seen += bins_[i].load(std::memory_order_relaxed);
    if (seen >= rank) return static_cast<double>(std::min(upper_edge(i), top));
  }
  return static_cast<double>(top);
}

double DurationHistogram::mean() const noexcept {
  const std::uint64_t n = count();
  return n == 0 ? 0.0 : static_cast<double>(sum_.load(std::memory_order_relaxed)) / static_cast<double>(n);
}

DurationSummary DurationHistogram::summary() const noexcept {
  return {percentile(0.50), percentile(0.99), max(), mean(), count()};
}

void DurationHistogram::reset() noexcept {
  for (auto& b : bins_) b.store(0, std::memory_order_relaxed);
  count_.store(0, std::memory_order_relaxed);
  max_.store(0, std::memory_order_relaxed);
  sum_.store(0, std::memory_order_relaxed);
}

const char* to_string(LoopComponent c) noexcept {
  switch (c) {
    case LoopComponent::kDeviceRead: return "device_read";
    case LoopComponent::kControl: return "control";
    case LoopComponent::kSlaveStep: return "slave_step";
    case LoopComponent::kForceCalc: return "force_calc";
    case LoopComponent::kDeviceWrite: return "device_write";
    case LoopComponent::kPublish: return "publish";
    case LoopComponent::kTick: return "tick";
    case LoopComponent::kPeriodError: return "period_error";
    case LoopComponent::kLateness: return "lateness";
  }
  return "unknown";
}

void LoopStats::reset() noexcept {
  for (auto& h : histograms) h.reset();
  ticks.store(0, std::memory_order_relaxed);
  missed.store(0, std::memory_order_relaxed);
}

}  // namespace telenano::runtime
