#include "telenano/net/command_validator.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::net {
namespace {

constexpr std::int64_t kMs = 1000000;  // [ns]

CommandLimits limits() {
  CommandLimits l;
  l.p_min = Vec3(-5e-6, -5e-6, -4e-6);
  l.p_max = Vec3(15e-6, 15e-6, 6e-6);
  return l;
}

CommandMessage command(std::uint64_t session, std::uint64_t seq, const Vec3& p = Vec3(5e-6, 5e-6, 1e-6)) {
  CommandMessage m;
  m.header = make_header(kSampleFrame);
  m.link.session = session;
  m.link.seq = seq;
  m.command.p_ST_ref = p;
  return m;
}

TEST(CommandValidator, AcceptsAWellFormedCommandInRange) {
  CommandValidator v(limits());
  EXPECT_EQ(v.check(command(1, 1), 10 * kMs), Verdict::kAccepted);
  EXPECT_EQ(v.check(command(1, 2, Vec3(15e-6, -5e-6, 6e-6)), 11 * kMs), Verdict::kAccepted);  // the corners are in
  EXPECT_EQ(v.counts().accepted, 2u);
  EXPECT_EQ(v.counts().rejected(), 0u);
  EXPECT_EQ(v.session(), 1u);
}

TEST(CommandValidator, RejectsAndCountsEachKindOfBadCommand) {
  CommandValidator v(limits());
  std::int64_t t = 10 * kMs;
  std::uint64_t seq = 0;
  ASSERT_EQ(v.check(command(1, ++seq), t += kMs), Verdict::kAccepted);

  CommandMessage m = command(1, ++seq);
  std::strcpy(m.header.frame_id, "device");
  EXPECT_EQ(v.check(m, t += kMs), Verdict::kMalformed);
  m = command(1, ++seq);
  m.header.nanosec = 1000000000u;
  EXPECT_EQ(v.check(m, t += kMs), Verdict::kMalformed);
  EXPECT_EQ(v.check(command(1, 0), t += kMs), Verdict::kMalformed);      // seq 0
  EXPECT_EQ(v.check(command(0, ++seq), t += kMs), Verdict::kMalformed);  // session 0

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(v.check(command(1, ++seq, Vec3(nan, 0, 0)), t += kMs), Verdict::kNonFinite);
  m = command(1, ++seq);
  m.command.v_ST_ref.z() = inf;
  EXPECT_EQ(v.check(m, t += kMs), Verdict::kNonFinite);
  m = command(1, ++seq);
  m.command.u_S.y() = -inf;
  EXPECT_EQ(v.check(m, t += kMs), Verdict::kNonFinite);

  EXPECT_EQ(v.check(command(1, ++seq, Vec3(5e-6, 5e-6, 6.001e-6)), t += kMs), Verdict::kOutOfRange);
  EXPECT_EQ(v.check(command(1, ++seq, Vec3(-1.0, 5e-6, 0)), t += kMs), Verdict::kOutOfRange);
  m = command(1, ++seq);
  m.command.v_ST_ref.x() = 2e-2;  // above 1e-2 m/s
  EXPECT_EQ(v.check(m, t += kMs), Verdict::kOutOfRange);
  m = command(1, ++seq);
  m.command.u_S.z() = -150.0;  // above 100 N
  EXPECT_EQ(v.check(m, t += kMs), Verdict::kOutOfRange);

  EXPECT_EQ(v.check(command(2, 1), t += kMs), Verdict::kForeign);  // master 1 is alive
  ASSERT_EQ(v.check(command(1, ++seq), t += kMs), Verdict::kAccepted);
  EXPECT_EQ(v.check(command(1, seq), t += kMs), Verdict::kStale);      // repeated
  EXPECT_EQ(v.check(command(1, seq - 3), t += kMs), Verdict::kStale);  // reordered

  const ValidatorCounts c = v.counts();
  EXPECT_EQ(c.accepted, 2u);
  EXPECT_EQ(c.malformed, 4u);
  EXPECT_EQ(c.non_finite, 3u);
  EXPECT_EQ(c.out_of_range, 4u);
  EXPECT_EQ(c.foreign, 1u);
  EXPECT_EQ(c.stale, 2u);
  EXPECT_EQ(c.rejected(), 14u);
}

TEST(CommandValidator, ASilentMasterCanBeReplacedByAnother) {
  CommandValidator v(limits());  // session_timeout 20 ms
  ASSERT_EQ(v.check(command(1, 10), 100 * kMs), Verdict::kAccepted);
  EXPECT_EQ(v.check(command(2, 1), 115 * kMs), Verdict::kForeign);
  EXPECT_EQ(v.check(command(2, 2), 125 * kMs), Verdict::kAccepted);  // 25 ms of silence from master 1
  EXPECT_EQ(v.session(), 2u);
  EXPECT_EQ(v.check(command(1, 11), 126 * kMs), Verdict::kForeign);
}

TEST(CommandValidator, AFloodIsCutToTheRateAfterTheBurst) {
  CommandLimits l = limits();
  l.max_rate_hz = 1000.0;
  l.burst = 8.0;
  CommandValidator v(l);
  std::int64_t t = 100 * kMs;
  int accepted = 0;
  for (std::uint64_t seq = 1; seq <= 100; ++seq) {
    accepted += v.check(command(1, seq), t) == Verdict::kAccepted;
    t += kMs / 10;  // 10 kHz: ten times the rate
  }
  // 8 back to back, then one per millisecond of the 9.9 ms that passed.
  EXPECT_GE(accepted, 8 + 9);
  EXPECT_LE(accepted, 8 + 10);
  EXPECT_EQ(v.counts().rate_limited, static_cast<std::uint64_t>(100 - accepted));
  // At the rate itself nothing is cut.
  CommandValidator w(l);
  for (std::uint64_t seq = 1; seq <= 100; ++seq) EXPECT_EQ(w.check(command(1, seq), t += kMs), Verdict::kAccepted);
}

TEST(CommandValidator, RefusesBadLimitsNamingThem) {
  auto name_of = [](CommandLimits l) -> std::string {
    try {
      CommandValidator v(l);
    } catch (const InvalidParameter& e) {
      return e.parameter();
    }
    return "accepted";
  };
  CommandLimits l = limits();
  l.p_max.z() = l.p_min.z();
  EXPECT_EQ(name_of(l), "p_max");
  l = limits();
  l.max_velocity = 0.0;
  EXPECT_EQ(name_of(l), "max_velocity");
  l = limits();
  l.burst = 0.5;
  EXPECT_EQ(name_of(l), "burst");
  EXPECT_EQ(name_of(limits()), "accepted");
  EXPECT_STREQ(to_string(Verdict::kOutOfRange), "out-of-range");
}

}  // namespace
}  // namespace telenano::net
