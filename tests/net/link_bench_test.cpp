#include "telenano/net/link_bench.hpp"

#include <gtest/gtest.h>

#include "net_fixture.hpp"
#include "telenano/core/error.hpp"

namespace telenano::net {
namespace {

TEST(LinkBench, RefusesBadParametersNamingThem) {
  LinkBenchParams p;
  p.domain = test::test_domain("bench_refuse");
  p.count = 10;
  try {
    (void)run_link_bench(p);
    FAIL() << "count 10 was accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("count"), std::string::npos);
  }
  p.count = 1000;
  p.rate_hz = 50.0;
  EXPECT_THROW(validate(p), InvalidParameter);
  p.rate_hz = 1000.0;
  p.domain.domain_id = 5000;
  EXPECT_THROW(validate(p), InvalidParameter);
}

// The bench's figures agree with one another (how fast the loopback is, is
// not asserted: that is the machine's).
TEST(LinkBench, AShortRunAccountsForEveryCommand) {
  LinkBenchParams p;
  p.count = 200;
  p.rate_hz = 1000.0;
  p.realtime = false;
  p.domain = test::test_domain("bench");
  const LinkBenchResult r = run_link_bench(p);
  ASSERT_TRUE(r.have_station) << "the slave station's report never came";
  EXPECT_GT(r.link.sent, 0u);
  EXPECT_LE(r.link.sent, p.count);  // one command a tick at most, for count ticks
  EXPECT_EQ(r.echoed + r.lost, r.link.sent);
  EXPECT_EQ(r.rtt.count, r.echoed);  // one round trip a returned echo
  EXPECT_GT(r.station.accepted, 0u);
  EXPECT_LE(r.station.accepted, r.link.sent);
  EXPECT_LE(r.baseline_lost, p.count);
  EXPECT_FALSE(r.realtime);
  EXPECT_FALSE(r.station.realtime);
}

}  // namespace
}  // namespace telenano::net
