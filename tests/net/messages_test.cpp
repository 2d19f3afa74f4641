#include "telenano/net/messages.hpp"

#include <time.h>

#include <cstring>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"

namespace telenano::net {
namespace {

TEST(Messages, AHeaderIsStampedNowInItsFrame) {
  timespec before{}, after{};
  clock_gettime(CLOCK_REALTIME, &before);
  const Header h = make_header(kSampleFrame);
  clock_gettime(CLOCK_REALTIME, &after);
  EXPECT_STREQ(h.frame_id, "sample");
  EXPECT_GE(h.sec, static_cast<std::int32_t>(before.tv_sec));
  EXPECT_LE(h.sec, static_cast<std::int32_t>(after.tv_sec));
  EXPECT_LT(h.nanosec, 1000000000u);
  EXPECT_STREQ(make_header(kDeviceFrame).frame_id, "device");
}

TEST(Messages, ALongFrameIdIsTruncatedAndTerminated) {
  const Header h = make_header("a_frame_name_far_longer_than_sixteen");
  EXPECT_EQ(std::strlen(h.frame_id), kFrameIdCapacity - 1);
  EXPECT_EQ(std::string(h.frame_id),
            std::string("a_frame_name_far_longer_than_sixteen").substr(0, kFrameIdCapacity - 1));
}

TEST(Messages, TheMonotonicClockNeverGoesBack) {
  std::int64_t last = monotonic_ns();
  for (int i = 0; i < 1000; ++i) {
    const std::int64_t now = monotonic_ns();
    EXPECT_GE(now, last);
    last = now;
  }
  EXPECT_GT(last, 0);
}

TEST(Messages, StampingAllocatesNothing) {
  AllocationGuard guard;
  for (int i = 0; i < 100; ++i) {
    (void)make_header(kSampleFrame);
    (void)monotonic_ns();
  }
  EXPECT_EQ(guard.count(), 0u);
}

TEST(Messages, SessionIdsAreNeverZeroAndDiffer) {
  std::set<std::uint64_t> ids;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t id = new_session_id();
    EXPECT_NE(id, 0u);
    ids.insert(id);
  }
  EXPECT_GT(ids.size(), 95u);  // 64 random bits: a repeat among 100 is all but impossible
}

TEST(Messages, DefaultsAreTheSafeOnes) {
  const StateMessage s;
  EXPECT_TRUE(s.holding);  // no command yet: the stage is held
  EXPECT_EQ(s.fault, slave::SlaveFault::kNone);
  const CommandMessage c;
  EXPECT_TRUE(c.command.hold);
  EXPECT_EQ(c.link.session, 0u);  // 0 is never a real session: the station refuses it
}

}  // namespace
}  // namespace telenano::net
