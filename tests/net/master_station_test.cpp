#include "telenano/net/master_station.hpp"

#include <sched.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#ifdef TELENANO_HAVE_NFQUEUE
#include "link_delay.hpp"
#endif
#include "net_fixture.hpp"
#include "telenano/core/error.hpp"
#include "telenano/master/device_specs.hpp"

extern char** environ;

namespace telenano::net {
namespace {

using runtime::LoopSample;

// --- a session in a network namespace of its own ---------------------------
//
// The test process forks a child that unshares its network namespace, brings
// its loopback up and, for the lossy-link test, puts `tc netem` on it; the
// child forks the slave station and runs the master, cuts the link for a
// while during the run, and leaves its figures in shared memory. Nothing of
// it can reach another interface: the namespace has only its own loopback.

// The full path of an iproute2 tool.
std::string tool(const char* name) {
  for (const char* dir : {"/usr/sbin/", "/sbin/", "/usr/bin/", "/bin/"}) {
    const std::string p = std::string(dir) + name;
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return name;
}

// Runs a command (no shell); its exit code, its stderr in `err`.
int run(const std::vector<std::string>& cmd, std::string* err = nullptr) {
  int pipefd[2];
  if (pipe(pipefd) != 0) return -1;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, pipefd[1], 2);
  posix_spawn_file_actions_addclose(&fa, pipefd[0]);
  std::vector<char*> argv;
  for (const auto& a : cmd) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(pipefd[1]);
  std::string text;
  char buf[512];
  for (ssize_t n; (n = read(pipefd[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  close(pipefd[0]);
  if (rc != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  if (err != nullptr) *err = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct LinkPlan {
  // A delayed, lossy loopback: `tc netem` when the kernel has it, else the
  // same in user space (iptables NFQUEUE + LinkDelay).
  double delay = 0.0;                // each way [s]; 0: none
  double loss = 0.0;                 // fraction of packets dropped
  std::vector<std::string> cut;      // the link goes away ...
  std::vector<std::string> restore;  // ... and comes back
  // (for a delayed link the cut drops every packet and is set by the impairment)
  double cut_at = 2.2;   // [s] after the session started
  double cut_for = 0.3;  // [s]
};

// The figures the children leave (plain data in shared memory).
struct NetnsResult {
  int setup = -1;                          // 0: namespace, loopback and impairment in place
  char note[256] = {};                     // why not
  char impairment[16] = {};                // "netem" or "nfqueue" (a delayed link)
  std::uint64_t delayed = 0, dropped = 0;  // packets through the user-space delay
  int station_rc = -1;
  LinkSnapshot master_link;
  control::ControllerWarnings warnings;
  double clamp = 0.0;        // the controller's force cap [N]
  double max_speed = 0.0;    // its stage speed cap [m/s]
  double rate_limit = 0.0;   // its force rate cap [N/s]
  double max_damping = 0.0;  // its passivity damping cap [N s/m]
  SlaveStationStats station;
};

void note(NetnsResult& r, const std::string& text) { std::strncpy(r.note, text.c_str(), sizeof r.note - 1); }

int netns_session(const LinkPlan& plan, const std::string& record, NetnsResult& r) {
  if (unshare(CLONE_NEWNET) != 0) {
    note(r, std::string("unshare(CLONE_NEWNET): ") + std::strerror(errno));
    r.setup = 1;
    return 1;
  }
  std::string err;
  if (run({tool("ip"), "link", "set", "lo", "up"}, &err) != 0) {
    note(r, "ip link set lo up: " + err);
    r.setup = 2;
    return 2;
  }
  std::vector<std::string> cut_cmd = plan.cut, restore_cmd = plan.restore;
#ifdef TELENANO_HAVE_NFQUEUE
  std::unique_ptr<test::LinkDelay> user_delay;
#endif
  if (plan.delay > 0.0) {
    const std::string tc = tool("tc"), ipt = tool("iptables");
    const std::string d = std::to_string(plan.delay * 1e3) + "ms";
    const std::string l = std::to_string(plan.loss * 100.0) + "%";
    std::string tc_err;
    if (run({tc, "qdisc", "add", "dev", "lo", "root", "netem", "delay", d, "loss", l}, &tc_err) == 0) {
      std::strncpy(r.impairment, "netem", sizeof r.impairment - 1);
      cut_cmd = {tc, "qdisc", "change", "dev", "lo", "root", "netem", "delay", d, "loss", "100%"};
      restore_cmd = {tc, "qdisc", "change", "dev", "lo", "root", "netem", "delay", d, "loss", l};
    } else {
#ifndef TELENANO_HAVE_NFQUEUE
      note(r, "tc netem: " + tc_err + "; and this build has no user-space delay (install libnetfilter-queue-dev)");
      r.setup = 3;
      return 3;
#else
      // No netem in this kernel: the queue is bound first, then every UDP
      // packet leaving lo goes through it.
      user_delay = std::make_unique<test::LinkDelay>(plan.delay, plan.loss);
      std::string why;
      if (!user_delay->start(why) ||
          run({ipt, "-A", "OUTPUT", "-o", "lo", "-p", "udp", "-j", "NFQUEUE", "--queue-num", "0"}, &err) != 0) {
        note(r, "tc netem: " + tc_err + "; NFQUEUE instead: " + why + err);
        r.setup = 3;
        return 3;
      }
      std::strncpy(r.impairment, "nfqueue", sizeof r.impairment - 1);
      cut_cmd = {ipt, "-I", "OUTPUT", "1", "-o", "lo", "-p", "udp", "-j", "DROP"};
      restore_cmd = {ipt, "-D", "OUTPUT", "-o", "lo", "-p", "udp", "-j", "DROP"};
#endif
    }
  }
  r.setup = 0;
  const DomainParams dp = test::test_domain("netns");
  test::Child station([&] {
    Domain d(dp);
    SlaveStation s(d, test::touch_station());
    s.start();
    s.wait();
    r.station = s.stats();
    return r.station.stop_requested ? 0 : 3;
  });
  Domain domain(dp);
  MasterStationParams p = test::touch_master();
  p.stack.device = "hand";  // a simulated operator: the loop closes through the hand
  p.stack.profile.approach_time = 1.0;
  p.stack.profile.hold_time = 3.0;
  p.stack.profile.retract_time = 1.0;
  p.stack.require_deadman = false;  // control resumes when the link is back
  p.stack.session.duration = 5.0;   // the hand does not end by itself
  MasterStation master(domain, p);
  r.clamp = master.controller().params().force_limits.max_force;
  r.max_speed = master.controller().params().stage_limits.max_speed;
  r.rate_limit = master.controller().params().force_limits.max_force_rate;
  r.max_damping = master.controller().params().passivity.max_damping;
  runtime::Recorder rec(record, runtime::RecorderParams{});
  rec.start();
  master.session().attach_recorder(rec);
  master.start();
  std::thread cut([&] {
    std::this_thread::sleep_for(std::chrono::duration<double>(plan.cut_at));
    (void)run(cut_cmd);
    std::this_thread::sleep_for(std::chrono::duration<double>(plan.cut_for));
    (void)run(restore_cmd);
  });
  master.wait();
  cut.join();
  master.session().detach_recorder();
  rec.stop();
  master.remote().request_stop();
  r.station_rc = station.wait(20.0);
  r.master_link = master.remote().link().snapshot();
  r.warnings = master.controller().state().warnings;
#ifdef TELENANO_HAVE_NFQUEUE
  if (user_delay) {  // it stops after the stations' DDS entities are gone (declared before them)
    r.delayed = user_delay->passed();
    r.dropped = user_delay->dropped();
  }
#endif
  return 0;
}

// Runs the plan in a child; false with the reason when the machine cannot.
bool in_namespace(const LinkPlan& plan, const std::string& record, NetnsResult& out, std::string& why) {
  if (::geteuid() != 0) {
    why = "needs root for unshare -n and tc (run the tests as root)";
    return false;
  }
  void* mem = mmap(nullptr, sizeof(NetnsResult), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mem == MAP_FAILED) {
    why = "mmap failed";
    return false;
  }
  NetnsResult* r = new (mem) NetnsResult;
  {
    test::Child child([&] { return netns_session(plan, record, *r); });
    const int rc = child.wait(90.0);
    out = *r;
    if (out.setup != 0) {
      why = out.note;
      munmap(mem, sizeof(NetnsResult));
      return false;
    }
    EXPECT_EQ(rc, 0) << "the namespace's master failed";
  }
  munmap(mem, sizeof(NetnsResult));
  return true;
}

// Root, namespaces and netem are part of CI: missing there is a failure,
// elsewhere a skip with the reason.
#define NETNS_OR_SKIP(ok, why)                                                     \
  if (!(ok)) {                                                                     \
    if (std::getenv("CI") != nullptr) FAIL() << "network-namespace test: " << why; \
    GTEST_SKIP() << "network-namespace test skipped: " << why;                     \
  }

double norm(const runtime::Triple& v) { return runtime::to_vec3(v).norm(); }

// What every namespace run must show: stable (no force above the clamp,
// the passivity account bounded), and the cut handled as specified.
void expect_stable_and_cut_handled(const runtime::Recording& rec, const NetnsResult& r) {
  const std::vector<LoopSample>& s = rec.samples;
  ASSERT_EQ(s.size(), 5000u);  // 1 + 3 + 1 s at 1 kHz
  EXPECT_EQ(r.station_rc, 0);
  double max_force = 0.0, min_energy = 0.0;
  std::size_t contact = 0;
  for (const LoopSample& x : s) {
    max_force = std::max(max_force, norm(x.f_DM));
    min_energy = std::min(min_energy, x.passivity_energy);
    contact += x.contact;
  }
  EXPECT_GT(contact, 0u) << "the tip touched";
  EXPECT_LE(max_force, r.clamp * (1.0 + 1e-12)) << "a force above the clamp reached the hand";
  EXPECT_GT(max_force, 0.1) << "the contact was felt";
  // The Hannaford-Ryu account (reset at each engagement) may dip when control
  // resumes on a hand the grip spring pushed in while the forces were off:
  // the spring gives back what it stored. It stays below the most a grip
  // can store at the clamp force, F^2 / k; a loop creating energy would not.
  const double grip = master::HandParams{}.stiffness;
  EXPECT_GT(min_energy, -r.clamp * r.clamp / grip);

  // The cut: the longest run of ticks the controller found the slave stale.
  std::size_t a = 0, b = 0;
  // (how many ticks the 300 ms take depends on how many deadlines a loaded
  // machine makes the loop skip)
  ASSERT_TRUE(test::longest_timeout_run(s, a, b)) << "the cut went unnoticed";
  ASSERT_GT(a, 100u);
  ASSERT_LT(b + 100, s.size());
  const std::size_t fresh = test::last_fresh(s, a - 1);
  // Forces to zero within the timeout: the watchdog trips 21 ticks (20 ms)
  // after the last fresh sample and the fade has brought the force down by then.
  EXPECT_EQ(a - fresh, 21u);
  // At the end of the fade (stale for the whole timeout) only the passivity
  // damping may be left: at most its cap times the hand's speed then.
  EXPECT_LE(norm(s[a - 1].f_DM), r.max_damping * norm(s[a - 1].v_DM) * (1.0 + 1e-9) + 1e-12)
      << "at the end of the fade only the passivity damping may be left; hand speed " << norm(s[a - 1].v_DM) << " m/s";
  for (std::size_t k = a; k <= b; ++k) {
    EXPECT_EQ(runtime::to_vec3(s[k].f_DM), Vec3::Zero()) << k;
    EXPECT_EQ(s[k].p_ST_cmd, s[a - 1].p_ST_cmd) << "the stage is held, tick " << k;
  }
  // A clean resume: engaged again, from the held setpoint, the force ramping up from zero.
  std::size_t e = b + 1;
  while (e < s.size() && s[e].control_status != static_cast<std::uint8_t>(control::ControlStatus::kOk)) ++e;
  ASSERT_LT(e, s.size()) << "control never resumed";
  EXPECT_LE((runtime::to_vec3(s[e].p_ST_cmd) - runtime::to_vec3(s[b].p_ST_cmd)).norm(),
            r.max_speed * 1e-3 * (1.0 + 1e-9));
  EXPECT_LE(norm(s[e].f_DM), r.rate_limit * 1e-3 * (1.0 + 1e-9));
  // Both sides saw the loss and the return; the station held its stage still.
  EXPECT_GE(r.master_link.link_losses, 1u);
  EXPECT_GE(r.master_link.reconnects, 1u);
  EXPECT_GE(r.station.holds, 1u);
  EXPECT_GE(r.station.resumes, 1u);
  EXPECT_LT(r.station.max_hold_drift, 1e-9);
  EXPECT_EQ(r.station.commands.malformed + r.station.commands.non_finite + r.station.commands.out_of_range +
                r.station.commands.foreign,
            0u);
}

TEST(MasterStation, InANetworkNamespaceALossyDelayedLinkStaysStableAndACutIsHandled) {
  // 20 ms each way (a 40 ms round trip), 5 % of the packets lost (tc netem,
  // or its user-space equivalent); the cut drops every packet for 300 ms.
  LinkPlan plan;
  plan.delay = 20e-3;
  plan.loss = 0.05;
  const std::string record = test::temp_path("netem.tnrec").string();
  NetnsResult r;
  std::string why;
  const bool ok = in_namespace(plan, record, r, why);
  NETNS_OR_SKIP(ok, why);
  const runtime::Recording rec = runtime::read_recording(record);
  std::filesystem::remove(record);
  expect_stable_and_cut_handled(rec, r);
  // The impairment was there: some 5 % of the states never came, and the
  // round trip is at least the two 20 ms delays (how much more depends on
  // how soon the stations' threads ran).
  std::printf("impairment: %s (%llu packets delayed, %llu dropped); master saw %llu lost of %llu, rtt p50 %.1f ms\n",
              r.impairment, static_cast<unsigned long long>(r.delayed), static_cast<unsigned long long>(r.dropped),
              static_cast<unsigned long long>(r.master_link.lost),
              static_cast<unsigned long long>(r.master_link.received), r.master_link.rtt_p50 * 1e3);
  EXPECT_GT(r.master_link.lost, r.master_link.received / 50);
  EXPECT_GE(r.master_link.rtt_p50, 2 * plan.delay);
}

TEST(MasterStation, InANetworkNamespaceALoopbackCutIsHandled) {
  // Without netem (some kernels lack it): the loopback itself goes down for 300 ms.
  const std::string ip = tool("ip");
  LinkPlan plan;
  plan.cut = {ip, "link", "set", "lo", "down"};
  plan.restore = {ip, "link", "set", "lo", "up"};
  const std::string record = test::temp_path("locut.tnrec").string();
  NetnsResult r;
  std::string why;
  const bool ok = in_namespace(plan, record, r, why);
  NETNS_OR_SKIP(ok, why);
  const runtime::Recording rec = runtime::read_recording(record);
  std::filesystem::remove(record);
  expect_stable_and_cut_handled(rec, r);
}

TEST(MasterStation, RefusesAFadeLongerThanTheLinkTimeoutAndNamesAMissingStation) {
  const DomainParams dp = test::test_domain("params");
  Domain domain(dp);
  MasterStationParams p = test::touch_master();
  p.fade = 30e-3;  // the link timeout is 20 ms
  try {
    MasterStation m(domain, p);
    FAIL() << "a 30 ms fade accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "fade");
  }
  p = test::touch_master();
  p.connect_timeout = 0.3;
  try {
    MasterStation m(domain, p);
    FAIL() << "connected to nobody";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(dp.ns), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace telenano::net
