#include "telenano/runtime/loop_stats.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"

namespace telenano::runtime {
namespace {

// A percentile read from the histogram is within one sub-bin (1/32) of the
// exact nearest-rank value, and never below it.
void expect_near_rank(const DurationHistogram& h, double q, double exact) {
  const double got = h.percentile(q);
  EXPECT_GE(got, exact) << "q " << q;
  EXPECT_LE(got, exact * (1.0 + 1.0 / 32.0) + 1.0) << "q " << q;
}

TEST(DurationHistogram, PercentilesOfAUniformDistribution) {
  DurationHistogram h;
  for (std::int64_t ns = 1; ns <= 100000; ++ns) h.record(ns);
  EXPECT_EQ(h.count(), 100000u);
  expect_near_rank(h, 0.5, 50000.0);
  expect_near_rank(h, 0.9, 90000.0);
  expect_near_rank(h, 0.99, 99000.0);
  EXPECT_EQ(h.percentile(1.0), 100000.0);  // capped at the largest value seen
  EXPECT_EQ(h.max(), 100000.0);
  EXPECT_DOUBLE_EQ(h.mean(), 50000.5);
}

TEST(DurationHistogram, PercentilesOfAnExponentialDistribution) {
  // Exact quantiles are -ln(1 - q) * scale; with 200,000 draws the sample
  // quantile is within a few tenths of a per cent of them.
  std::mt19937_64 rng(7);
  std::exponential_distribution<double> d(1.0 / 20000.0);  // mean 20 us
  DurationHistogram h;
  for (int i = 0; i < 200000; ++i) h.record(std::llround(d(rng)));
  for (double q : {0.5, 0.9, 0.99}) {
    const double exact = -std::log(1.0 - q) * 20000.0;
    EXPECT_NEAR(h.percentile(q), exact, exact * (1.0 / 32.0 + 0.03)) << "q " << q;
  }
  EXPECT_NEAR(h.mean(), 20000.0, 200.0);
}

TEST(DurationHistogram, SmallDurationsAreExact) {
  DurationHistogram h;
  for (int i = 0; i < 10; ++i) h.record(3);
  h.record(40);
  EXPECT_EQ(h.percentile(0.5), 3.0);
  EXPECT_EQ(h.percentile(1.0), 40.0);
}

TEST(DurationHistogram, EmptyNegativeAndReset) {
  DurationHistogram h;
  EXPECT_EQ(h.percentile(0.5), 0.0);
  EXPECT_EQ(h.mean(), 0.0);
  h.record(-5);  // counts as 0
  EXPECT_EQ(h.count(), 1u);
  EXPECT_EQ(h.max(), 0.0);
  EXPECT_EQ(h.percentile(std::nan("")), 0.0);
  h.record(1000);
  h.reset();
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.max(), 0.0);
  EXPECT_EQ(h.percentile(0.99), 0.0);
}

TEST(DurationHistogram, EveryDurationLiesAtOrBelowItsBinsUpperEdge) {
  std::uint64_t last_bin = 0;
  for (std::uint64_t ns = 0; ns < (1u << 20); ns += 7) {
    const std::size_t bin = DurationHistogram::bin_of(ns);
    EXPECT_LE(ns, DurationHistogram::upper_edge(bin));
    if (bin > 0) {
      EXPECT_GT(ns, DurationHistogram::upper_edge(bin - 1));
    }
    EXPECT_GE(bin, last_bin);
    last_bin = bin;
  }
  EXPECT_EQ(DurationHistogram::bin_of(~std::uint64_t{0}), DurationHistogram::kBins - 1);
}

TEST(DurationHistogram, RecordingAllocatesNothing) {
  DurationHistogram h;
  AllocationGuard guard;
  for (int i = 0; i < 1000; ++i) h.record(i * 977);
  EXPECT_EQ(guard.count(), 0u);
}

TEST(LoopStats, ComponentsHaveTheirJsonNamesAndResetTogether) {
  EXPECT_EQ(std::string(to_string(LoopComponent::kPeriodError)), "period_error");
  EXPECT_EQ(std::string(to_string(LoopComponent::kSlaveStep)), "slave_step");
  EXPECT_EQ(std::string(to_string(LoopComponent::kLateness)), "lateness");
  LoopStats s;
  s[LoopComponent::kTick].record(100);
  s.ticks.store(5);
  s.missed.store(2);
  s.reset();
  EXPECT_EQ(s[LoopComponent::kTick].count(), 0u);
  EXPECT_EQ(s.ticks.load(), 0u);
  EXPECT_EQ(s.missed.load(), 0u);
}

}  // namespace
}  // namespace telenano::runtime
