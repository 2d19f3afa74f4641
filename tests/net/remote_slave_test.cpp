#include "telenano/net/remote_slave.hpp"

#include <sys/syscall.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "net_fixture.hpp"
#include "no_system_calls.hpp"
#include "sanitized.hpp"
#include "telenano/core/alloc_guard.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/realtime.hpp"

namespace telenano::net {
namespace {

using runtime::LoopSample;

TEST(RemoteSlave, TheZTouchOverTwoProcessesGivesTheInProcessPullOff) {
  const DomainParams dp = test::test_domain("touch");
  test::Child station([&] { return test::run_station(dp, test::touch_station()); });
  const test::Touch reference = test::in_process_touch();

  Domain domain(dp);
  MasterStation master(domain, test::touch_master());
  const runtime::Recording rec = test::run_recorded(master, test::temp_path("touch.tnrec"));
  master.remote().request_stop();
  EXPECT_EQ(station.wait(), 0) << "the station ends on the master's request";

  const test::Touch net = test::touch_of(rec);
  EXPECT_EQ(net.ticks, 4501u);  // the scripted motion: 2 + 0.5 + 2 s at 1 kHz
  if (telenano::test::kSanitized) GTEST_SKIP() << telenano::test::kSanitizedSkip;
  EXPECT_GT(net.contact_ticks, 0u) << "the tip touched";
  EXPECT_EQ(rec.samples.back().contact, 0u) << "and came off again";
  // The pull-off of the paper's silicon pair, about -80 nN, as in one process;
  // the two runs differ by their noise and by the states the master's ticks
  // did not see (test::kMissedStatesForce).
  EXPECT_NEAR(reference.pull_off, -80e-9, 12e-9);
  EXPECT_NEAR(net.pull_off, reference.pull_off, test::kMissedStatesForce);
  EXPECT_NEAR(net.max_repulsive, reference.max_repulsive, 0.1 * reference.max_repulsive);
  EXPECT_EQ(master.remote().last_state().commands_rejected, 0u);
  // Every tick's command was written or superseded by the next one before the
  // network thread came to it (how many of each depends on the machine's load).
  const LinkSnapshot link = master.remote().link().snapshot();
  EXPECT_GT(link.sent, 0u);
  EXPECT_LE(link.sent + master.remote().superseded(), net.ticks);
  EXPECT_GT(master.remote().echoed(), 0u);
  EXPECT_LE(master.remote().echoed(), link.sent);
  EXPECT_EQ(link.late, 0u);  // loopback does not reorder
}

TEST(RemoteSlave, HapticTicksWithARemoteSlaveAllocateNothingAndMakeNoSystemCall) {
  ASSERT_TRUE(alloc_hook_installed());
  const DomainParams dp = test::test_domain("rt");
  test::Child station([&] { return test::run_station(dp, test::touch_station(40.0)); });
  // The master in a child of its own: its ticking thread is sandboxed, its
  // DDS threads are not (the filter is per thread).
  telenano::test::forbidden_call() = -1;  // in memory the child shares
  test::Child master_process([&] {
    Domain domain(dp);
    MasterStationParams p = test::touch_master();
    p.stack.profile.name = "hold";
    p.stack.profile.hold_time = 30.0;
    p.publish_state = false;
    MasterStation master(domain, p);
    runtime::Session& s = master.session();
#if defined(__SANITIZE_ADDRESS__)
    // UBSan's vptr check probes memory with a pipe the first time it meets a
    // dynamic type and caches the answer: the same ticks first fill that cache.
    for (int i = 0; i < 200; ++i) s.tick();
#endif
    const AllocationGuard guard;
    if (!telenano::test::forbid_system_calls_on_this_thread()) return 3;
    // Ticks at 1 kHz, waiting by spinning on the clock (a sleep is a system
    // call), until 500 commands have made the round trip through the station
    // (or 20 s have passed: a loaded machine delays them, it does not stop them).
    Clock::time_point deadline = Clock::now();
    for (int i = 0; i < 1500 || (master.remote().echoed() < 500 && i < 20000); ++i) {
      deadline += std::chrono::milliseconds(1);
      s.tick();
      while (Clock::now() < deadline) {
      }
    }
    const int rc = (guard.count() == 0 ? 0 : 10) + (master.remote().echoed() >= 500 ? 0 : 20);
    telenano::test::exit_without_cleanup(rc);  // no destructors: this thread may not close anything
  });
  const int rc = master_process.wait(60.0);
  EXPECT_EQ(rc, 0) << (rc == telenano::test::kForbiddenCallExit
                           ? "a tick made system call " + std::to_string(telenano::test::forbidden_call()) +
                                 " (see /usr/include/x86_64-linux-gnu/asm/unistd_64.h)"
                       : rc == 10 ? "a tick allocated"
                       : rc == 20 ? "the exchange did not run"
                                  : "the master failed (" + std::to_string(rc) + ")");
}

TEST(RemoteSlave, AStalledStationFadesTheForceOutHoldsTheStageAndControlResumes) {
  const DomainParams dp = test::test_domain("stall");
  test::Child station([&] { return test::run_station(dp, test::touch_station()); });
  Domain domain(dp);
  MasterStationParams p = test::touch_master();
  p.stack.profile.approach_time = 1.0;
  p.stack.profile.hold_time = 3.0;  // pressing on the apex from 1 s to 4 s
  p.stack.profile.retract_time = 1.0;
  p.stack.require_deadman = false;  // control resumes as soon as the link is back
  MasterStation master(domain, p);
  std::thread stall([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(2200));
    ::kill(station.pid(), SIGSTOP);  // the station freezes: nothing answers
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ::kill(station.pid(), SIGCONT);
  });
  const runtime::Recording rec = test::run_recorded(master, test::temp_path("stall.tnrec"));
  stall.join();
  master.remote().request_stop();
  EXPECT_EQ(station.wait(), 0);

  const std::vector<LoopSample>& s = rec.samples;
  std::size_t a = 0, b = 0;
  // (how many ticks the 200 ms take depends on how many deadlines a loaded
  // machine makes the master's loop skip)
  ASSERT_TRUE(test::longest_timeout_run(s, a, b)) << "the stall went unnoticed";
  ASSERT_GT(a, 100u);
  ASSERT_LT(b + 100, s.size());

  // The last fresh sample before it: every fresh reading differs (noise), a stale one repeats.
  const std::size_t fresh = test::last_fresh(s, a - 1);
  auto force = [&](std::size_t k) { return runtime::to_vec3(s[k].f_DM).norm(); };
  // The watchdog trips on the 21st tick after it (20 ms at 1 kHz). Up to
  // 5 ms the sample is used as it is (the force limiter may still catch up
  // with its last step); then the force fades linearly, never growing, to
  // zero by the timeout.
  EXPECT_EQ(a - fresh, 21u);
  const double f5 = force(fresh + 5);
  ASSERT_GT(f5, 0.1) << "pressing on the apex: a few tenths of a newton at the hand";
  for (std::size_t k = fresh + 6; k < a; ++k) EXPECT_LE(force(k), force(k - 1) + 1e-12) << k - fresh;
  EXPECT_NEAR(force(fresh + 13), f5 * 7.0 / 15.0, 1e-3 * f5);  // 13 ms old: (20 - 13) / 15 of it
  EXPECT_LT(force(a - 1), 1e-12);
  // While the link is gone: no force, the stage held where it was.
  for (std::size_t k = a; k <= b; ++k) {
    EXPECT_EQ(runtime::to_vec3(s[k].f_DM), Vec3::Zero()) << k;
    EXPECT_EQ(s[k].p_ST_cmd, s[a - 1].p_ST_cmd) << k;
    EXPECT_NE(s[k].control_status, static_cast<std::uint8_t>(control::ControlStatus::kOk)) << k;
  }
  // Back: engaged again, re-indexed on the held setpoint (no jump), the force ramping up from zero.
  std::size_t e = b + 1;
  while (e < s.size() && s[e].control_status != static_cast<std::uint8_t>(control::ControlStatus::kOk)) ++e;
  ASSERT_LT(e, s.size()) << "control never resumed";
  const control::ControllerParams& cp = master.controller().params();
  EXPECT_LE((runtime::to_vec3(s[e].p_ST_cmd) - runtime::to_vec3(s[b].p_ST_cmd)).norm(),
            cp.stage_limits.max_speed * 1e-3 * (1.0 + 1e-9));
  EXPECT_LE(runtime::to_vec3(s[e].f_DM).norm(), cp.force_limits.max_force_rate * 1e-3 * (1.0 + 1e-9));
  const LinkSnapshot link = master.remote().link().snapshot();
  EXPECT_GE(link.link_losses, 1u);
  EXPECT_GE(link.reconnects, 1u);
}

TEST(RemoteSlave, ConnectNamesTheDomainAndNamespaceWhenNoStationAnswers) {
  const DomainParams dp = test::test_domain("nobody");
  Domain domain(dp);
  RemoteSlave remote(domain, RemoteSlaveParams{});
  try {
    remote.connect(0.3);
    FAIL() << "connected to nobody";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("domain " + std::to_string(dp.domain_id)), std::string::npos) << what;
    EXPECT_NE(what.find(dp.ns), std::string::npos) << what;
  }
}

TEST(RemoteSlave, RefusesANonFiniteCommandItselfAndBadParameters) {
  const DomainParams dp = test::test_domain("local");
  Domain domain(dp);
  RemoteSlave remote(domain, RemoteSlaveParams{});
  control::StageCommand c;
  c.p_ST_ref.x() = std::numeric_limits<double>::quiet_NaN();
  remote.command(c);
  EXPECT_EQ(remote.status().warnings.rejected_commands, 1u);
  EXPECT_NE(remote.status().flags & slave::status_flags::kCommandRejected, 0u);
  remote.step(0.0);
  EXPECT_EQ(remote.status().warnings.bad_time_steps, 1u);
  RemoteSlaveParams p;
  p.poll = 2e-3;  // longer than the lead
  EXPECT_THROW(RemoteSlave(domain, p), InvalidParameter);
  p = RemoteSlaveParams{};
  p.rate_hz = 50.0;
  EXPECT_THROW(RemoteSlave(domain, p), InvalidParameter);
}

}  // namespace
}  // namespace telenano::net
