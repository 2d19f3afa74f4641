#include "telenano/runtime/realtime_loop.hpp"

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::runtime {
namespace {

RealtimeLoopParams plain(double rate_hz = 2000.0) {
  RealtimeLoopParams p;
  p.rate_hz = rate_hz;
  p.realtime = false;  // the tests assert what happened, not how promptly
  p.spin_margin = 50e-6;
  return p;
}

TEST(RealtimeLoop, EndsWhenTheTickSaysSo) {
  RealtimeLoop loop;
  LoopStats stats;
  int ticks = 0;
  loop.start(plain(), stats, 0, [&]() noexcept { return ++ticks < 7; });
  loop.join();
  EXPECT_FALSE(loop.running());
  EXPECT_EQ(ticks, 7);
  EXPECT_EQ(stats[LoopComponent::kLateness].count(), 7u);
  EXPECT_EQ(stats[LoopComponent::kPeriodError].count(), 6u);
}

// The duration is loop time, counted in ticks, so it is exact however late
// the ticks come; ticks run by hand before the start count towards it.
TEST(RealtimeLoop, StopsAfterTheDurationOfLoopTime) {
  for (std::uint64_t before : {0u, 5u}) {
    RealtimeLoop loop;
    LoopStats stats;
    RealtimeLoopParams p = plain(1000.0);
    p.duration = 0.02;
    int ticks = 0;
    loop.start(p, stats, before, [&]() noexcept {
      ++ticks;
      return true;
    });
    loop.join();
    EXPECT_EQ(ticks, 20 - static_cast<int>(before)) << "ticks before " << before;
  }
}

TEST(RealtimeLoop, AStopRequestEndsIt) {
  RealtimeLoop loop;
  LoopStats stats;
  std::atomic<int> ticks{0};
  loop.start(plain(), stats, 0, [&]() noexcept {
    ticks.fetch_add(1);
    return true;
  });
  EXPECT_TRUE(loop.running());
  while (ticks.load() < 3) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  loop.stop();
  EXPECT_FALSE(loop.running());
  const int after = ticks.load();
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(ticks.load(), after);
  loop.stop();  // twice is fine
}

TEST(RealtimeLoop, CountsWhatTheTicksAllocate) {
  RealtimeLoop quiet;
  LoopStats stats;
  int n = 0;
  quiet.start(plain(), stats, 0, [&]() noexcept { return ++n < 5; });
  quiet.join();
  EXPECT_EQ(quiet.allocations(), 0u);

  RealtimeLoop noisy;
  n = 0;
  std::string kept;
  noisy.start(plain(), stats, 0, [&]() noexcept {
    kept = std::string(100 + static_cast<std::size_t>(n), 'x');  // a new buffer each tick
    return ++n < 5;
  });
  noisy.join();
  EXPECT_GE(noisy.allocations(), 5u);
}

TEST(RealtimeLoop, WithoutRealtimeNothingIsAskedFor) {
  RealtimeLoop loop;
  LoopStats stats;
  loop.start(plain(), stats, 0, []() noexcept { return false; });
  loop.join();
  EXPECT_FALSE(loop.realtime_granted());
  EXPECT_EQ(loop.pinned_cpu(), -1);
}

TEST(RealtimeLoop, RefusesBadParametersAndASecondStart) {
  RealtimeLoop loop;
  LoopStats stats;
  RealtimeLoopParams p = plain();
  p.rate_hz = 0.0;
  EXPECT_THROW(loop.start(p, stats, 0, [] { return false; }), InvalidParameter);
  p = plain();
  p.spin_margin = -1.0;
  EXPECT_THROW(loop.start(p, stats, 0, [] { return false; }), InvalidParameter);
  p = plain();
  p.duration = -1.0;
  EXPECT_THROW(loop.start(p, stats, 0, [] { return false; }), InvalidParameter);

  loop.start(plain(), stats, 0, [] { return true; });
  EXPECT_THROW(loop.start(plain(), stats, 0, [] { return true; }), Error);
  loop.stop();
  // Joined: it may start again.
  int n = 0;
  loop.start(plain(), stats, 0, [&] { return ++n < 2; });
  loop.join();
  EXPECT_EQ(n, 2);
}

}  // namespace
}  // namespace telenano::runtime
