#include "telenano/core/realtime.hpp"

#include <sys/syscall.h>

#include <chrono>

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

TEST(Realtime, WaitingAllocatesNothing) {
  AllocationGuard guard;
  for (int i = 0; i < 20; ++i) sleep_until_then_spin(Clock::now() + 100us, 50us);
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace telenano
