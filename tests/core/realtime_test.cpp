#include "telenano/core/realtime.hpp"

#include <sys/syscall.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <future>
#include <memory>
#include <thread>

#include <gtest/gtest.h>

#include "no_system_calls.hpp"
#include "telenano/core/alloc_guard.hpp"

namespace telenano {
namespace {

using namespace std::chrono_literals;

// Only the ordering is asserted: the wake-up never comes before the deadline.
// How late it comes is a benchmark figure on a shared machine, not a test.
TEST(Realtime, NeverWakesBeforeTheDeadline) {
  for (int i = 0; i < 50; ++i) {
    const auto deadline = Clock::now() + 200us;
    sleep_until_then_spin(deadline, 50us);
    EXPECT_GE(Clock::now(), deadline);
  }
}

// A deadline already passed, or within the spin margin, is waited for
// without a system call (no sleep); one beyond the margin sleeps first, so
// that the loop does not spin whole periods under SCHED_FIFO.
TEST(Realtime, SleepsOnlyUntilTheSpinMargin) {
  const test::SandboxResult past = test::run_without_system_calls([] {
    sleep_until_then_spin(Clock::now() - 1s, 50us);
    sleep_until_then_spin(Clock::now() + 20us, 50us);
  });
  EXPECT_TRUE(past.clean()) << "system call " << past.forbidden << ", wait status " << past.status;
  const test::SandboxResult future = test::run_without_system_calls([] {
    sleep_until_then_spin(Clock::now() + 10ms, 50us);
  });
  EXPECT_EQ(future.forbidden, SYS_clock_nanosleep);
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

TEST(Realtime, SleepUntilNsReachesTheTime) {
  const std::int64_t t = now_ns() + 2'000'000;
  EXPECT_EQ(sleep_until_ns(t), 0);
  EXPECT_GE(now_ns(), t);
  EXPECT_EQ(sleep_until_ns(now_ns() - 1'000'000), 0);  // passed: returns at once
}

// A time clock_nanosleep refuses returns its error instead of retrying for
// ever. The call runs on a detached thread so that a regression fails the
// test instead of hanging it.
int sleep_until_ns_within(std::int64_t t_ns, std::chrono::seconds limit) {
  auto done = std::make_shared<std::promise<int>>();
  std::future<int> result = done->get_future();
  std::thread([done, t_ns] { done->set_value(sleep_until_ns(t_ns)); }).detach();
  if (result.wait_for(limit) != std::future_status::ready) return -1;
  return result.get();
}

TEST(Realtime, SleepUntilNsReturnsOnAnInvalidTime) {
  EXPECT_EQ(sleep_until_ns_within(-1, 5s), EINVAL);
  EXPECT_EQ(sleep_until_ns_within(-3'000'000'000, 5s), EINVAL);
}

TEST(Realtime, WaitingAllocatesNothing) {
  AllocationGuard guard;
  for (int i = 0; i < 20; ++i) sleep_until_then_spin(Clock::now() + 100us, 50us);
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace telenano
