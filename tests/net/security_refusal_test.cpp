// A secure station among would-be masters that must be refused: one
// without keys, one with another CA's keys, one whose certificate expired,
// and a watcher trying to command; then a master with the lab's keys, whose
// identical commands are accepted (so the refusals are the station's doing,
// not a deaf station's).
#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <new>
#include <thread>

#include <dds/dds.h>
#include <gtest/gtest.h>

#include "net_fixture.hpp"
#include "security_fixture.hpp"
#include "telenano/core/error.hpp"
#include "telenano/net/channels.hpp"
#include "telenano/net/messages.hpp"
#include "telenano/net/refusals.hpp"

namespace telenano::net {
namespace {

// How long each refused master keeps trying once the station is up [s]:
// a secure handshake on loopback takes milliseconds.
constexpr double kTryFor = 4.0;

// What one would-be master did (plain data in memory shared with the test).
struct Attempt {
  int joined = 0;       // its participant was made
  int writer_made = 0;  // its command writer was made
  std::uint32_t max_matched = 0;
  std::uint64_t written = 0;
  std::uint64_t states_seen = 0;  // the station's states it read
  int raw_rc = 0;                 // Cyclone's own answer to the expired identity
  char error[384] = {};
};

struct RefusalShared {
  std::atomic<bool> station_up{false};
  std::atomic<bool> control_go{false};
  double target[3] = {};  // a command the station would accept [m]
  Attempt keyless, foreign, expired, watcher, control;
};

void attempt_note(Attempt& a, const std::string& text) { std::strncpy(a.error, text.c_str(), sizeof a.error - 1); }

bool wait_flag(const std::atomic<bool>& f, double seconds) {
  return test::eventually([&] { return f.load(); }, seconds);
}

CommandMessage command_at(const double* p, std::uint64_t seq) {
  CommandMessage m;
  m.header = make_header(kSampleFrame);
  m.link.session = 4242;
  m.link.seq = seq;
  m.link.sent_ns = monotonic_ns();
  m.command.p_ST_ref = Vec3(p[0], p[1], p[2]);
  m.command.hold = false;
  return m;
}

// Writes commands for `seconds` (or until `enough` matched readers were
// seen, then 0.5 s more), counting what matched.
void command_for(Writer<CommandMessage>& w, const RefusalShared& s, Attempt& a, double seconds, bool until_matched) {
  const auto start = std::chrono::steady_clock::now();
  auto until = start + std::chrono::duration<double>(seconds);
  bool extended = false;
  while (std::chrono::steady_clock::now() < until) {
    (void)w.write(command_at(s.target, ++a.written));
    a.max_matched = std::max(a.max_matched, w.matched());
    if (until_matched && a.max_matched > 0 && !extended) {
      until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
      extended = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

int try_to_command(const DomainParams& dp, RefusalShared& s, Attempt& a) {
  if (!wait_flag(s.station_up, 60.0)) return 4;
  try {
    Domain d(dp);
    a.joined = 1;
    Writer<CommandMessage> w(d);
    a.writer_made = 1;
    command_for(w, s, a, kTryFor, false);
  } catch (const std::exception& e) {
    attempt_note(a, e.what());
  }
  return 0;
}

// The expired identity: refused by the enclave check, and by Cyclone's own
// authentication when the check is bypassed (its properties handed to DDS as they are).
int expired_master(const DomainParams& dp, RefusalShared& s, Attempt& a) {
  if (!wait_flag(s.station_up, 60.0)) return 4;
  try {
    Domain d(dp);
    a.joined = 1;
  } catch (const std::exception& e) {
    attempt_note(a, e.what());
  }
  DomainParams plain = dp;
  plain.security_dir.clear();
  ::setenv("CYCLONEDDS_URI", cyclone_config(plain).c_str(), 1);  // loopback only, as the others
  dds_qos_t* q = dds_create_qos();
  for (const auto& [k, v] : security_properties(enclave_files(dp.security_dir, dp.enclave)))
    dds_qset_prop(q, k.c_str(), v.c_str());
  a.raw_rc = dds_create_participant(dp.domain_id, q, nullptr);
  dds_delete_qos(q);
  if (a.raw_rc > 0) dds_delete(a.raw_rc);
  return 0;
}

// A watcher reads the session and tries to write a command.
int watcher_commanding(const DomainParams& dp, RefusalShared& s, Attempt& a) {
  if (!wait_flag(s.station_up, 60.0)) return 4;
  try {
    Domain d(dp);
    a.joined = 1;
    Reader<StateMessage> states(d);
    (void)test::eventually(
        [&] {
          StateMessage m;
          while (states.take(m)) ++a.states_seen;
          return a.states_seen >= 10;
        },
        kTryFor);
    Writer<CommandMessage> w(d);  // its permissions publish nothing: DDS refuses
    a.writer_made = 1;
    command_for(w, s, a, kTryFor, false);
  } catch (const std::exception& e) {
    attempt_note(a, e.what());
  }
  return 0;
}

int lab_master(const DomainParams& dp, RefusalShared& s, Attempt& a) {
  if (!wait_flag(s.control_go, 120.0)) return 4;
  Domain d(dp);
  a.joined = 1;
  Writer<CommandMessage> w(d);
  a.writer_made = 1;
  command_for(w, s, a, 30.0, true);
  return 0;
}

TEST(SecurityRefusal, KeylessForeignExpiredAndWatcherMastersAreRefusedAndTheStageNeverMoves) {
  const test::TestKeys& k = test::test_keys();
  void* mem = mmap(nullptr, sizeof(RefusalShared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(mem, MAP_FAILED);
  RefusalShared& s = *new (mem) RefusalShared;
  // The point the station's stage holds before any command, 2 nm lower:
  // what every master here sends.
  const SlaveStationParams sp = test::touch_station(60.0);
  {
    runtime::TeleopStack stack(sp.stack);
    const Vec3 p = stack.afm().parameters().stage.coarse.position + Vec3(0.0, 0.0, -2e-9);
    for (int i = 0; i < 3; ++i) s.target[i] = p[i];
  }
  // One domain and namespace for all (named here: test_domain is the process's own).
  const char* ns = "refusal";
  // A domain id no other test takes (theirs are 100-219, test_domain): the
  // station counts refusals per domain id, and would count another test's
  // participants on it too.
  const auto own = [](DomainParams p) {
    p.domain_id = 230;
    return p;
  };
  const DomainParams keyless_dp = own(test::test_domain(ns));
  const DomainParams foreign_dp = own(test::secure_domain(ns, k.foreign, "master"));
  const DomainParams expired_dp = own(test::secure_domain(ns, k.lab, "expired"));
  const DomainParams watcher_dp = own(test::secure_domain(ns, k.lab, "watch"));
  const DomainParams master_dp = own(test::secure_domain(ns, k.lab, "master"));
  {
    test::Child keyless([&] { return try_to_command(keyless_dp, s, s.keyless); });
    test::Child foreign([&] { return try_to_command(foreign_dp, s, s.foreign); });
    test::Child expired([&] { return expired_master(expired_dp, s, s.expired); });
    test::Child watcher([&] { return watcher_commanding(watcher_dp, s, s.watcher); });
    test::Child control([&] { return lab_master(master_dp, s, s.control); });

    // The counts are the process's for the domain id: earlier tests' are taken off.
    const RefusalCounts before = refusals(master_dp.domain_id);
    const auto since = [&](const RefusalCounts& c) {
      RefusalCounts d;
      d.unauthenticated = c.unauthenticated - before.unauthenticated;
      d.authentication = c.authentication - before.authentication;
      d.permissions = c.permissions - before.permissions;
      d.endpoint = c.endpoint - before.endpoint;
      d.admitted = c.admitted - before.admitted;
      return d;
    };
    Domain domain(own(test::secure_domain(ns, k.lab, "slave")));
    SlaveStation station(domain, sp);
    station.start();
    s.station_up = true;
    for (test::Child* c : {&keyless, &foreign, &expired, &watcher}) EXPECT_EQ(c->wait(60.0), 0);
    // The station's own account (net/refusals.hpp): the keyless master
    // refused as unauthenticated; the foreign CA's by its handshake, which
    // never completed (whichever side checked the other's certificate;
    // counted once kHandshakeGrace passed or the master left); the watcher
    // admitted. The expired identity never made a participant (Cyclone
    // refuses it locally), and the watcher never made a command writer: of
    // those the station sees nothing to refuse.
    (void)test::eventually(
        [&] {
          const RefusalCounts r = since(station.stats().link.refusals);
          return r.unauthenticated >= 1 && r.authentication >= 1;
        },
        30.0);
    const SlaveStationStats refused = station.stats();
    s.control_go = true;
    EXPECT_EQ(control.wait(60.0), 0);
    const SlaveStationStats after = station.stats();
    station.stop();

    // Nothing of the refused masters reached the station: no command
    // judged, none even counted by its link; the stage held where it was.
    EXPECT_EQ(refused.commands.accepted, 0u);
    EXPECT_EQ(refused.commands.rejected(), 0u);
    EXPECT_EQ(refused.link.received, 0u);
    EXPECT_TRUE(refused.holding);
    const RefusalCounts r = since(refused.link.refusals);
    EXPECT_EQ(r.unauthenticated, 1u) << "the keyless master";
    EXPECT_EQ(r.authentication, 1u) << "the foreign CA's master";
    EXPECT_EQ(r.permissions, 0u);
    EXPECT_EQ(r.endpoint, 0u);
    EXPECT_EQ(r.participants(), 2u);
    EXPECT_EQ(r.admitted, 1u) << "the watcher, whose keys are the lab's";
    EXPECT_EQ(since(domain.refusals()).participants(), 2u);
    // The lab's master, sending the very same commands, drives it.
    EXPECT_GT(s.control.max_matched, 0u);
    // (once it stops, the station holds again after its link timeout)
    EXPECT_GT(after.commands.accepted, 0u);
    EXPECT_GT(after.link.received, 0u);
    EXPECT_EQ(since(after.link.refusals).participants(), 2u) << "the lab's master is not refused";
    EXPECT_EQ(since(after.link.refusals).admitted, 2u);
  }
  // Each refusal, as its master saw it.
  EXPECT_EQ(s.keyless.joined, 1);
  EXPECT_GT(s.keyless.written, 100u);
  EXPECT_EQ(s.keyless.max_matched, 0u) << "a participant without keys matched the station";
  EXPECT_EQ(s.foreign.joined, 1) << s.foreign.error;  // its own keystore is sound
  EXPECT_GT(s.foreign.written, 100u);
  EXPECT_EQ(s.foreign.max_matched, 0u) << "another CA's master matched the station";
  EXPECT_EQ(s.expired.joined, 0);
  EXPECT_NE(std::string(s.expired.error).find("expired on"), std::string::npos) << s.expired.error;
  EXPECT_LT(s.expired.raw_rc, 0) << "Cyclone made a participant of an expired identity";
  EXPECT_EQ(s.watcher.joined, 1) << s.watcher.error;
  EXPECT_GE(s.watcher.states_seen, 10u) << "the watcher sees the session";
  EXPECT_EQ(s.watcher.writer_made, 0) << "a watcher made a command writer";
  EXPECT_NE(std::string(s.watcher.error).find("dds_create_writer"), std::string::npos) << s.watcher.error;
  s.~RefusalShared();
  munmap(mem, sizeof(RefusalShared));
}

}  // namespace
}  // namespace telenano::net
