#include "telenano/net/link_monitor.hpp"

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::net {
namespace {

constexpr std::int64_t kMillisecondNs = 1000000;  // [ns]

TEST(LinkMonitor, CountsLostLateAndGapsFromTheSequence) {
  LinkMonitor m(LinkParams{});  // 20 ms timeout, 3 ms gap
  std::int64_t t = 1000 * kMillisecondNs;
  for (std::uint64_t seq : {1, 2, 3, 6, 7, 5, 8}) {  // 4 and 5 missing, then 5 arrives late
    m.on_receive(11, seq, t);
    t += kMillisecondNs;
  }
  m.on_receive(11, 9, t + 4 * kMillisecondNs);  // 5 ms after the previous: a gap
  const LinkSnapshot s = m.snapshot();
  EXPECT_EQ(s.received, 8u);
  EXPECT_EQ(s.lost, 2u);
  EXPECT_EQ(s.late, 1u);
  EXPECT_EQ(s.gaps, 1u);
  EXPECT_NEAR(s.max_gap, 5e-3, 1e-12);
  EXPECT_EQ(s.peer_sessions, 1u);
  EXPECT_TRUE(s.up);
}

TEST(LinkMonitor, ALinkLossIsCountedOnceAndItsEndAsAReconnect) {
  LinkMonitor m(LinkParams{});
  m.on_receive(3, 1, 100 * kMillisecondNs);
  EXPECT_TRUE(m.check(110 * kMillisecondNs));
  EXPECT_TRUE(m.check(120 * kMillisecondNs));   // exactly the timeout: still up
  EXPECT_FALSE(m.check(121 * kMillisecondNs));  // past it: lost
  EXPECT_FALSE(m.check(200 * kMillisecondNs));
  EXPECT_EQ(m.snapshot().link_losses, 1u);
  m.on_receive(3, 2, 300 * kMillisecondNs);
  const LinkSnapshot s = m.snapshot();
  EXPECT_TRUE(s.up);
  EXPECT_EQ(s.reconnects, 1u);
  EXPECT_EQ(s.lost, 0u);
  EXPECT_NEAR(s.max_gap, 0.2, 1e-12);
}

TEST(LinkMonitor, AnAnnouncedEndIsACloseNotALoss) {
  LinkMonitor m(LinkParams{});
  m.on_receive(3, 1, 100 * kMillisecondNs);
  m.expect_end();
  EXPECT_FALSE(m.check(200 * kMillisecondNs));
  LinkSnapshot s = m.snapshot();
  EXPECT_EQ(s.link_losses, 0u);
  EXPECT_EQ(s.closes, 1u);
  // The next silence is a loss again.
  m.on_receive(3, 2, 300 * kMillisecondNs);
  EXPECT_FALSE(m.check(400 * kMillisecondNs));
  s = m.snapshot();
  EXPECT_EQ(s.link_losses, 1u);
  EXPECT_EQ(s.closes, 1u);
}

TEST(LinkMonitor, ARestartedPeerStartsItsSequenceAfresh) {
  LinkMonitor m(LinkParams{});
  m.on_receive(1, 500, 1 * kMillisecondNs);
  m.on_receive(2, 1, 2 * kMillisecondNs);  // a new run: seq 1 is no reordering, 501.. not lost
  m.on_receive(2, 2, 3 * kMillisecondNs);
  const LinkSnapshot s = m.snapshot();
  EXPECT_EQ(s.lost, 0u);
  EXPECT_EQ(s.late, 0u);
  EXPECT_EQ(s.peer_sessions, 2u);
}

TEST(LinkMonitor, RoundTripPercentilesInSeconds) {
  LinkMonitor m(LinkParams{});
  for (int i = 0; i < 99; ++i) m.on_round_trip(50000);  // 50 us
  m.on_round_trip(2000000);                             // one 2 ms outlier
  const LinkSnapshot s = m.snapshot();
  EXPECT_EQ(s.rtt_count, 100u);
  EXPECT_NEAR(s.rtt_p50, 50e-6, 50e-6 / 32);  // within one histogram bin
  EXPECT_NEAR(s.rtt_max, 2e-3, 1e-12);
  EXPECT_EQ(m.snapshot().sent, 0u);
  m.on_sent();
  EXPECT_EQ(m.snapshot().sent, 1u);
}

TEST(LinkMonitor, RefusesBadParametersNamingThem) {
  LinkParams p;
  p.timeout = 0.0;
  try {
    LinkMonitor m(p);
    FAIL() << "a zero timeout accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "link_timeout");
  }
  p = LinkParams{};
  p.gap = 30e-3;  // longer than the timeout
  try {
    LinkMonitor m(p);
    FAIL() << "a gap above the timeout accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "link_gap");
  }
}

}  // namespace
}  // namespace telenano::net
