#include "telenano/net/watcher.hpp"

#include <sys/mman.h>

#include <atomic>
#include <chrono>
#include <new>
#include <thread>

#include <gtest/gtest.h>

#include "net_fixture.hpp"
#include "sanitized.hpp"

namespace telenano::net {
namespace {

// What a viewer process reports back (plain data in shared memory).
struct Seen {
  // Set by the test once the station has ended: the sequence number of the
  // last state it published. The viewer stays until it has that state, or
  // until no state came for kQuiet (best effort: the last ones can be lost).
  std::atomic<std::uint64_t> last_seq{0};
  std::uint64_t slave_states = 0;
  std::uint64_t master_states = 0;
  std::uint64_t tip_positions = 0;
  std::uint64_t tip_wrenches = 0;
  std::uint64_t newest_seq = 0;  // of the newest slave state it received
  bool have_station = false;
  bool have_master = false;
  double fz_min = 0.0;
  char surface[64] = {};
  char device[16] = {};
};

int watch(const DomainParams& dp, Seen* out) {
  Domain domain(dp);
  Watcher w(domain);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  constexpr auto kQuiet = std::chrono::seconds(3);
  std::uint64_t seen_seq = 0;
  auto quiet_since = std::chrono::steady_clock::now();
  auto done = [&] {
    const std::uint64_t last = out->last_seq.load();
    const std::uint64_t seq = w.stats().last_state.link.seq;
    const auto now = std::chrono::steady_clock::now();
    if (seq != seen_seq) {
      seen_seq = seq;
      quiet_since = now;
    }
    return last != 0 && (seq == last || now - quiet_since > kQuiet);
  };
  while (!done() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const WatchStats s = w.stats();
  out->slave_states = s.slave_states;
  out->master_states = s.master_states;
  out->tip_positions = s.tip_positions;
  out->tip_wrenches = s.tip_wrenches;
  out->newest_seq = s.last_state.link.seq;
  out->have_station = s.have_station;
  out->have_master = s.have_master;
  out->fz_min = s.fz_min;
  s.station.surface.copy(out->surface, sizeof out->surface - 1);
  s.master.device.copy(out->device, sizeof out->device - 1);
  return 0;
}

// Shared with the children: the two viewers' reports and the station's statistics.
struct Shared {
  Seen seen[2];
  SlaveStationStats station;
};

TEST(Watcher, TwoViewersWatchATouchWithoutDisturbingIt) {
  const DomainParams dp = test::test_domain("watch");
  void* mem = mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(mem, MAP_FAILED);
  Shared* shared = new (mem) Shared;
  Seen* seen = shared->seen;
  test::Child station([&] { return test::run_station(dp, test::touch_station(), &shared->station); });
  // The viewers join before the master and stay until after the station's end.
  test::Child viewer0([&] { return watch(dp, &seen[0]); });
  test::Child viewer1([&] { return watch(dp, &seen[1]); });

  Domain domain(dp);
  MasterStation master(domain, test::touch_master());
  const runtime::Recording rec = test::run_recorded(master, test::temp_path("watch.tnrec"));
  const test::Touch reference = test::in_process_touch();
  master.remote().request_stop();
  EXPECT_EQ(station.wait(), 0);
  const SlaveStationStats st = shared->station;
  ASSERT_GT(st.link.sent, 0u) << "the station published no state";
  seen[0].last_seq = st.link.sent;  // a state's sequence number counts the states published
  seen[1].last_seq = st.link.sent;
  EXPECT_EQ(viewer0.wait(100.0), 0);
  EXPECT_EQ(viewer1.wait(100.0), 0);

  // The session is the one of a single process...
  const test::Touch net = test::touch_of(rec);
  EXPECT_EQ(net.ticks, 4501u);
  const bool forces = !telenano::test::kSanitized;  // see sanitized.hpp
  if (forces) {
    EXPECT_NEAR(st.fz_min, reference.pull_off, 3e-9);
    EXPECT_NEAR(net.pull_off, reference.pull_off, test::kMissedStatesForce);
  }
  EXPECT_EQ(master.remote().last_state().commands_rejected, 0u);  // viewers write nothing
  // ...and both viewers followed it to its end: every topic, the stations'
  // configurations, the station's last state. How many of the best-effort
  // keep-last-1 samples a viewer kept depends on how late its receive thread
  // ran; the attraction it saw can be no more than the station's, and no
  // less than kMissedStatesForce short of it.
  for (const Seen* pv : {&seen[0], &seen[1]}) {
    const Seen& v = *pv;
    // The viewer followed the station to its end: its newest state is the
    // last one, or one of the last 0.1 s of them when those were lost.
    EXPECT_LE(v.newest_seq, st.link.sent);
    EXPECT_GE(v.newest_seq + 100, st.link.sent) << "the viewer's newest state is one of the station's last";
    EXPECT_GT(v.slave_states, 0u);
    EXPECT_LE(v.slave_states, st.link.sent);
    EXPECT_GT(v.tip_positions, 0u);
    EXPECT_GT(v.tip_wrenches, 0u);
    EXPECT_GT(v.master_states, 0u);
    EXPECT_TRUE(v.have_station);
    EXPECT_TRUE(v.have_master);
    EXPECT_STREQ(v.surface, test::kTouchSurface);
    EXPECT_STREQ(v.device, "scripted");
    EXPECT_GE(v.fz_min, st.fz_min);
    if (forces) {
      EXPECT_NEAR(v.fz_min, st.fz_min, test::kMissedStatesForce);
    }
  }
  shared->~Shared();
  munmap(mem, sizeof(Shared));
  if (!forces) GTEST_SKIP() << telenano::test::kSanitizedSkip;
}

}  // namespace
}  // namespace telenano::net
