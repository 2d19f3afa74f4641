#include "telenano/runtime/loop_bench.hpp"

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::runtime {
namespace {

LoopBenchParams short_run() {
  LoopBenchParams p;
  p.rate_hz = 1000.0;
  p.seconds = 0.05;
  p.realtime = false;  // what happened is asserted, not how promptly
  return p;
}

// The run lasts its loop time exactly (counted in ticks) and times every tick.
TEST(LoopBench, RunsTheWholeTickForItsLoopTime) {
  const LoopBenchResult r = run_loop_bench(short_run());
  EXPECT_EQ(r.ticks, 50u);
  EXPECT_EQ(r[LoopComponent::kTick].count, 50u);
  EXPECT_EQ(r[LoopComponent::kSlaveStep].count, 50u);
  EXPECT_EQ(r[LoopComponent::kPeriodError].count, 49u);
  EXPECT_GT(r[LoopComponent::kTick].max, 0.0);
  EXPECT_LE(r[LoopComponent::kTick].p50, r[LoopComponent::kTick].p99);
  EXPECT_DOUBLE_EQ(r.spin_margin, 200e-6);  // the Session's automatic margin at 1 kHz
  EXPECT_FALSE(r.realtime);
  EXPECT_EQ(r.cpu, -1);
}

TEST(LoopBench, TheBaselineOnlySleeps) {
  LoopBenchParams p = short_run();
  p.sleep_only = true;
  p.spin_margin = 100e-6;  // ignored
  const LoopBenchResult r = run_loop_bench(p);
  EXPECT_EQ(r.spin_margin, 0.0);
  EXPECT_EQ(r.ticks, 50u);
}

TEST(LoopBench, RefusesWhatTheSessionRefuses) {
  LoopBenchParams p = short_run();
  p.rate_hz = 50.0;
  EXPECT_THROW((void)run_loop_bench(p), InvalidParameter);
}

}  // namespace
}  // namespace telenano::runtime
