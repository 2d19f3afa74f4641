#include "telenano/net/slave_station.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "net_fixture.hpp"
#include "telenano/core/alloc_guard.hpp"
#include "telenano/core/error.hpp"
#include "telenano/net/channels.hpp"
#include "telenano/net/remote_slave.hpp"
#include "telenano/net/watcher.hpp"
#include "telenano/physics/cantilever.hpp"
#include "telenano/surface/write_gsf.hpp"

namespace telenano::net {
namespace {

// A station and, on a second participant of the same domain, a master's raw
// endpoints: what the test writes reaches the station exactly as sent.
struct Rig {
  DomainParams dp;
  Domain station_domain;
  Domain test_domain;
  SlaveStation station;
  Writer<CommandMessage> commands;
  Writer<RequestMessage> requests;
  Reader<StateMessage> states;
  std::uint64_t session = 77;
  std::uint64_t seq = 0;

  explicit Rig(const char* name, SlaveStationParams p = test::touch_station())
      : dp(test::test_domain(name)),
        station_domain(dp),
        test_domain(dp),
        station(station_domain, p),
        commands(test_domain),
        requests(test_domain),
        states(test_domain) {
    EXPECT_TRUE(
        test::eventually([&] { return commands.matched() > 0 && requests.matched() > 0 && states.matched() > 0; }));
  }
  // The point the tip starts at: where the stage holds before any command [m].
  Vec3 origin() const { return station.afm().parameters().stage.coarse.position; }
  CommandMessage command(const Vec3& p) {
    CommandMessage m;
    m.header = make_header(kSampleFrame);
    m.link.session = session;
    m.link.seq = ++seq;
    m.link.sent_ns = monotonic_ns();
    m.command.p_ST_ref = p;
    m.command.hold = false;
    return m;
  }
  // Sends and waits until the station has judged it (accepted or rejected).
  void send(const CommandMessage& m) {
    const ValidatorCounts before = station.stats().commands;
    ASSERT_TRUE(commands.write(m));
    ASSERT_TRUE(test::eventually([&] {
      const ValidatorCounts c = station.stats().commands;
      return c.accepted + c.rejected() > before.accepted + before.rejected();
    }));
  }
  void ticks(int n) {
    for (int i = 0; i < n; ++i) station.tick();
  }
};

TEST(SlaveStation, RejectsAndCountsMalformedAndOutOfRangeCommandsAndKeepsTheLastValidOne) {
  Rig rig("reject");
  const Vec3 target = rig.origin() + Vec3(0.0, 0.0, -5e-9);
  const CommandMessage valid = rig.command(target);
  rig.send(valid);
  rig.ticks(50);
  // The answer echoes the command (the master's round trip is measured from it).
  StateMessage answer;
  ASSERT_TRUE(test::eventually([&] { return rig.states.take(answer); }));
  EXPECT_EQ(answer.link.echo_seq, valid.link.seq);
  EXPECT_EQ(answer.link.echo_sent_ns, valid.link.sent_ns);
  EXPECT_GE(answer.link.echo_dwell_ns, 0);
  EXPECT_EQ(answer.link.session, rig.station.session());

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec3 far = rig.origin() + Vec3(0.0, 0.0, -1e-3);  // 1 mm down: past the 5 um z travel
  CommandMessage m = rig.command(target);
  std::strcpy(m.header.frame_id, "device");
  rig.send(m);  // malformed
  m = rig.command(target);
  m.header.nanosec = 2000000000u;
  rig.send(m);                                 // malformed
  rig.send(rig.command(Vec3(nan, 0.0, 0.0)));  // non-finite
  m = rig.command(target);
  m.command.u_S.x() = std::numeric_limits<double>::infinity();
  rig.send(m);                 // non-finite
  rig.send(rig.command(far));  // out of range
  m = rig.command(target);
  m.command.v_ST_ref.z() = -1.0;  // 1 m/s
  rig.send(m);                    // out of range
  m = rig.command(far);
  m.link.session = 78;
  rig.send(m);                    // out of range (checked before the sender)
  rig.send(rig.command(target));  // valid: master 77 is alive
  m = rig.command(target);
  m.link.session = 78;
  rig.send(m);  // foreign
  m = rig.command(far);
  m.link.seq = 1;  // out of range before stale
  rig.send(m);
  m = rig.command(target);
  m.link.seq = valid.link.seq;
  rig.send(m);  // stale: repeated

  const SlaveStationStats s = rig.station.stats();
  EXPECT_EQ(s.commands.accepted, 2u);
  EXPECT_EQ(s.commands.malformed, 2u);
  EXPECT_EQ(s.commands.non_finite, 2u);
  EXPECT_EQ(s.commands.out_of_range, 4u);
  EXPECT_EQ(s.commands.foreign, 1u);
  EXPECT_EQ(s.commands.stale, 1u);
  EXPECT_EQ(s.commands.rejected(), 10u);

  // None reached the instrument: it still servoes to the valid setpoint,
  // nothing was clamped to the travel, nothing non-finite was refused there.
  rig.ticks(50);
  const slave::SlaveReading& r = rig.station.afm().reading();
  EXPECT_NEAR(r.p_ST.z(), target.z(), 1e-9);
  EXPECT_EQ(rig.station.stats().stage_clamps, 0u);
  EXPECT_EQ(rig.station.stats().rejected_by_instrument, 0u);
}

TEST(SlaveStation, HoldsTheStageWhenCommandsStopAndResumesOnTheNext) {
  Rig rig("hold");
  const Vec3 target = rig.origin() + Vec3(2e-9, 0.0, -10e-9);
  rig.send(rig.command(target));
  rig.ticks(15);
  EXPECT_FALSE(rig.station.stats().holding);
  rig.ticks(7);  // the 22nd tick finds the command 21 ms old: past the 20 ms timeout
  SlaveStationStats s = rig.station.stats();
  EXPECT_TRUE(s.holding);
  EXPECT_EQ(s.holds, 1u);
  rig.ticks(200);  // 0.2 s held: the stage stays where the master left it
  s = rig.station.stats();
  EXPECT_LT(s.max_hold_drift, 1e-9);  // sensor noise (0.05 nm RMS per axis), no motion
  EXPECT_NEAR(rig.station.afm().reading().p_ST.z(), target.z(), 1e-9);
  StateMessage st;
  while (rig.states.take(st)) {
  }
  rig.send(rig.command(target + Vec3(0.0, 0.0, -1e-9)));
  rig.ticks(1);
  s = rig.station.stats();
  EXPECT_FALSE(s.holding);
  EXPECT_EQ(s.resumes, 1u);
  EXPECT_EQ(s.holds, 1u);
}

TEST(SlaveStation, AnAnnouncedEndIsAReleaseNotALinkLoss) {
  Rig rig("release");
  rig.station.start();
  const Vec3 target = rig.origin();
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(rig.commands.write(rig.command(target)));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  RequestMessage r;
  r.header = make_header(kSampleFrame);
  r.session = rig.session;
  r.code = RequestCode::kRelease;
  ASSERT_TRUE(rig.requests.write(r));
  ASSERT_TRUE(test::eventually([&] { return rig.station.stats().holding; }));
  ASSERT_TRUE(test::eventually([&] { return !rig.station.stats().link.up; }));
  const SlaveStationStats s = rig.station.stats();
  EXPECT_EQ(s.releases, 1u);
  EXPECT_EQ(s.link.closes, 1u);
  // A loaded machine may stall this thread past the 20 ms link timeout
  // between two commands: each such loss ended with the next command.
  EXPECT_EQ(s.holds, s.resumes);
  EXPECT_EQ(s.link.link_losses, s.link.reconnects);
  rig.station.stop();
}

TEST(SlaveStation, WithoutAMasterItPublishesItsStateAndTheRos2MirrorsForViewers) {
  Rig rig("idle");
  Reader<PointStampedMessage> positions(rig.test_domain);
  Reader<WrenchStampedMessage> wrenches(rig.test_domain);
  Reader<StationConfigMessage> config(rig.test_domain);
  rig.station.start();
  int states = 0;
  StateMessage s;
  ASSERT_TRUE(test::eventually([&] {
    while (rig.states.take(s)) ++states;
    return states >= 100;
  }));
  EXPECT_TRUE(s.holding);
  EXPECT_STREQ(s.header.frame_id, "sample");
  EXPECT_EQ(s.link.echo_seq, 0u);  // nobody to answer
  PointStampedMessage p;
  ASSERT_TRUE(test::eventually([&] { return positions.take(p); }));
  EXPECT_STREQ(p.header.frame_id, "sample");
  EXPECT_NEAR(p.point.z(), rig.origin().z(), 1e-9);
  WrenchStampedMessage w;
  ASSERT_TRUE(test::eventually([&] { return wrenches.take(w); }));
  EXPECT_TRUE(w.force.allFinite());
  EXPECT_EQ(w.torque, Vec3::Zero());
  StationConfigMessage c;
  ASSERT_TRUE(test::eventually([&] { return config.take(c); }));
  EXPECT_EQ(c.surface, "synthetic:tips,xres=128,yres=128");
  EXPECT_EQ(c.session, rig.station.session());
  EXPECT_EQ(c.rate_hz, 1000.0);
  EXPECT_EQ(c.substeps, 100u);
  EXPECT_EQ(c.link_timeout, 20e-3);
  // The accepted range is the fine stage's travel around the coarse stage.
  EXPECT_NEAR(c.range_max.z() - c.range_min.z(), 10e-6, 1e-15);
  EXPECT_NEAR(c.range_max.x() - c.range_min.x(), 20e-6, 1e-15);
  EXPECT_GT(c.max_force, 0.0);
  // What a remote view needs of the instrument: the channel, the tip, and kz
  // (the paper's calibrated 8 N/m unless the configuration says otherwise).
  EXPECT_EQ(c.surface_channel, -1);
  EXPECT_DOUBLE_EQ(c.kz, physics::Cantilever(test::touch_station().stack.afm.cantilever).kz());
  EXPECT_GT(c.kz, 1.0);
  EXPECT_EQ(c.tip_radius, test::touch_station().stack.afm.interaction.contact.radius);
  rig.station.stop();
}

TEST(SlaveStation, PublishesItsObjectsToLateMastersAndViewers) {
  SlaveStationParams p = test::touch_station();
  const surface::HeightMap scan = runtime::load_stack_scan(p.stack);
  p.stack.objects.spheres.push_back({Vec3(scan.x_of_col(20), scan.y_of_row(20), 0.0), 25e-9, "gold"});
  p.stack.objects.spheres.push_back({Vec3(scan.x_of_col(60), scan.y_of_row(20), 0.0), 40e-9, "latex"});
  p.stack.objects.rods.push_back(
      {Vec3(scan.x_of_col(30), scan.y_of_row(90), 0.0), Vec3(scan.x_of_col(50), scan.y_of_row(90), 0.0), 1e-9, "cnt"});
  Rig rig("objects", p);
  ASSERT_EQ(rig.station.objects().size(), 3u);
  rig.station.start();
  // Joined after the station published them (transient-local): a viewer and a master.
  Watcher watcher(rig.test_domain);
  RemoteSlave remote(rig.test_domain, RemoteSlaveParams{});
  ASSERT_TRUE(test::eventually([&] { return watcher.stats().objects.size() == 3 && remote.objects().size() == 3; }))
      << watcher.stats().objects.size() << " objects at the viewer, " << remote.objects().size() << " at the master";
  const objects::Scene seen = remote.objects();
  const objects::Scene& sent = rig.station.objects();
  EXPECT_EQ(seen.spheres[1].centre_S, sent.spheres[1].centre_S) << "resting, as the station has them";
  EXPECT_EQ(seen.spheres[1].material, "latex");
  EXPECT_EQ(seen.rods[0].end1_S, sent.rods[0].end1_S);
  const WatchStats w = watcher.stats();
  EXPECT_EQ(w.objects.session(), rig.station.session());
  EXPECT_EQ(w.objects.malformed(), 0u);
  EXPECT_EQ(w.object_states, 3u);
  rig.station.stop();
}

TEST(SlaveStation, ItsLoopAllocatesNothingWhileDriven) {
  ASSERT_TRUE(alloc_hook_installed());
  Rig rig("alloc");
  rig.station.start();
  const Vec3 o = rig.origin();
  // A master moving down 0.1 nm a millisecond, until the station has ticked
  // and taken 200 of its commands (a loaded machine takes longer, that is all).
  auto driven = [&] {
    const SlaveStationStats s = rig.station.stats();
    return s.ticks >= 200 && s.commands.accepted >= 200;
  };
  for (int i = 0; i < 60000 && !driven(); ++i) {
    ASSERT_TRUE(rig.commands.write(rig.command(o + Vec3(0.0, 0.0, -1e-10 * std::min(i, 300)))));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  rig.station.stop();
  const SlaveStationStats s = rig.station.stats();
  EXPECT_GE(s.ticks, 200u);
  EXPECT_GE(s.commands.accepted, 200u);
  EXPECT_EQ(rig.station.loop_allocations(), 0u);
}

TEST(SlaveStation, APushedSphereIsPublishedAsItMovesAndTheLoopStillAllocatesNothing) {
  ASSERT_TRUE(alloc_hook_installed());
  // A flat 2 x 2 um substrate, a gold sphere at (1, 1) um, the tip's side 1 nm from it.
  const auto flat = telenano::test::temp_path("station-push-flat.gsf");
  surface::write_gsf_file(flat, surface::make_height_map(128, 128, 2e-6, 2e-6));
  SlaveStationParams p = test::touch_station();
  p.stack.surface = flat.string();
  p.stack.objects.spheres.push_back({Vec3(1e-6, 1e-6, 0.0), 25e-9, "gold"});
  p.stack.afm.interaction.friction_coefficient = 0.0;
  const double dz = 30e-9 + 2e-9 - 25e-9, dx = std::sqrt(56e-9 * 56e-9 - dz * dz);
  p.stack.start = runtime::StartPoint::kGiven;
  p.stack.start_xyz = Vec3(1e-6 - dx, 1e-6, 2e-9);
  Rig rig("push", p);
  ASSERT_NE(rig.station.object_world(), nullptr);
  Watcher watcher(rig.test_domain);
  rig.station.start();
  const Vec3 o = rig.origin();
  auto sphere_x = [&] {
    const WatchStats w = watcher.stats();
    return w.objects.size() == 1 ? w.objects.states().begin()->second.end0_S.x() : 0.0;
  };
  ASSERT_TRUE(test::eventually([&] { return sphere_x() > 0.0; }));
  const double x0 = sphere_x();
  // A master moving the tip 0.1 nm a millisecond along +x, 30 nm in all,
  // until the viewer has seen the sphere go 25 nm (a loaded machine takes
  // longer). The sphere, adhered to the tip, follows the servo's jitter back
  // and forth by a few picometres, so what is asserted after is 20 nm.
  for (int i = 0; i < 60000 && sphere_x() - x0 < 25e-9; ++i) {
    ASSERT_TRUE(rig.commands.write(rig.command(o + Vec3(1e-10 * std::min(i, 300), 0.0, 0.0))));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  rig.station.stop();
  EXPECT_GT(sphere_x() - x0, 20e-9);
  const SlaveStationStats s = rig.station.stats();
  EXPECT_GT(s.object_states, 0u);
  EXPECT_EQ(s.dropped_object_states, 0u);
  EXPECT_GT(watcher.stats().objects.states().begin()->second.version, 1u);
  EXPECT_EQ(rig.station.loop_allocations(), 0u);
  std::filesystem::remove(flat);
}

TEST(SlaveStation, ItsOwnForceLimitHoldsWhateverTheMasterSendsAndARequestClearsIt) {
  SlaveStationParams p = test::touch_station();
  p.stack.afm.protection.max_force = 100e-9;  // the station's Fz_max: 100 nN
  Rig rig("requests", p);
  rig.station.start();
  const Vec3 o = rig.origin();
  StateMessage s;
  // A master pressing 60 nm below the start (40 nm into the apex, 8 N/m:
  // some 300 nN): the probe-broken fault latches at 100 nN.
  bool broken = false;
  for (int i = 0; i < 2000 && !broken; ++i) {
    ASSERT_TRUE(rig.commands.write(rig.command(o + Vec3(0.0, 0.0, -std::min(60e-9, 0.1e-9 * i)))));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    while (rig.states.take(s)) broken = broken || s.fault == slave::SlaveFault::kProbeBroken;
  }
  ASSERT_TRUE(broken);
  EXPECT_EQ(s.max_force, 100e-9);
  // Motion towards the sample is blocked from then on.
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(rig.commands.write(rig.command(o + Vec3(0.0, 0.0, -60e-9))));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  while (rig.states.take(s)) {
  }
  EXPECT_LT(s.peak_force, 200e-9);
  // Retract, then a new probe.
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(rig.commands.write(rig.command(o)));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  RequestMessage r;
  r.header = make_header(kSampleFrame);
  r.session = rig.session;
  r.code = RequestCode::kClearFault;
  ASSERT_TRUE(rig.requests.write(r));
  ASSERT_TRUE(test::eventually([&] { return rig.station.stats().fault == slave::SlaveFault::kNone; }));
  r.code = RequestCode::kStop;
  ASSERT_TRUE(rig.requests.write(r));
  ASSERT_TRUE(test::eventually([&] { return !rig.station.running(); }));
  EXPECT_TRUE(rig.station.stats().stop_requested);
  rig.station.wait();
}

TEST(SlaveStation, RefusesBadParametersNamingThem) {
  const DomainParams dp = test::test_domain("params");
  Domain d(dp);
  auto name_of = [&](SlaveStationParams p) -> std::string {
    try {
      SlaveStation s(d, p);
    } catch (const InvalidParameter& e) {
      return e.parameter();
    } catch (const FileError& e) {
      return e.path();
    }
    return "accepted";
  };
  SlaveStationParams p = test::touch_station();
  p.stack.session.rate_hz = 50.0;
  EXPECT_EQ(name_of(p), "rate_hz");
  p = test::touch_station();
  p.link.timeout = 0.0;
  EXPECT_EQ(name_of(p), "link_timeout");
  p = test::touch_station();
  p.max_velocity = -1.0;
  EXPECT_EQ(name_of(p), "max_velocity");
  p = test::touch_station();
  p.stack.surface = "/nonexistent/scan.gwy";
  EXPECT_EQ(name_of(p), "/nonexistent/scan.gwy");
}

}  // namespace
}  // namespace telenano::net
