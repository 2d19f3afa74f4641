#include "telenano/net/channels.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include <gtest/gtest.h>

#include "net_fixture.hpp"

namespace telenano::net {
namespace {

// One message through a writer of one participant to a reader of another.
template <class M>
M round_trip(const char* name, const M& sent) {
  const DomainParams p = test::test_domain(name);
  Domain a(p);
  Domain b(p);
  Writer<M> w(a);
  Reader<M> r(b);
  EXPECT_TRUE(test::eventually([&] { return w.matched() > 0 && r.matched() > 0; }));
  EXPECT_TRUE(w.write(sent));
  M got{};
  EXPECT_TRUE(test::eventually([&] { return r.take(got); }));
  return got;
}

TEST(Channels, WireTypesCarryTheRos2Names) {
  EXPECT_STREQ(wire_type_name<PointStampedMessage>(), "geometry_msgs::msg::dds_::PointStamped_");
  EXPECT_STREQ(wire_type_name<WrenchStampedMessage>(), "geometry_msgs::msg::dds_::WrenchStamped_");
  EXPECT_STREQ(wire_type_name<CommandMessage>(), "telenano_msgs::msg::dds_::StageCommand_");
  EXPECT_STREQ(wire_type_name<StateMessage>(), "telenano_msgs::msg::dds_::SlaveState_");
  EXPECT_STREQ(wire_type_name<StationConfigMessage>(), "telenano_msgs::msg::dds_::StationConfig_");
}

TEST(Channels, AStageCommandArrivesBitForBit) {
  CommandMessage c;
  c.header = make_header(kSampleFrame);
  c.link = LinkStamp{7, 42, 1234567, 41, 1200000, 350};
  c.command.p_ST_ref = Vec3(5e-6, 5e-6, 0.8e-6 + 1e-15);
  c.command.v_ST_ref = Vec3(-1e-9, 2e-9, 3e-9);
  c.command.u_S = Vec3(0.1, -0.2, 0.3);
  c.command.hold = false;
  const CommandMessage g = round_trip("cmd", c);
  EXPECT_STREQ(g.header.frame_id, "sample");
  EXPECT_EQ(g.header.sec, c.header.sec);
  EXPECT_EQ(g.header.nanosec, c.header.nanosec);
  EXPECT_EQ(g.link.session, 7u);
  EXPECT_EQ(g.link.seq, 42u);
  EXPECT_EQ(g.link.sent_ns, 1234567);
  EXPECT_EQ(g.link.echo_seq, 41u);
  EXPECT_EQ(g.link.echo_sent_ns, 1200000);
  EXPECT_EQ(g.link.echo_dwell_ns, 350);
  EXPECT_EQ(g.command.p_ST_ref, c.command.p_ST_ref);
  EXPECT_EQ(g.command.v_ST_ref, c.command.v_ST_ref);
  EXPECT_EQ(g.command.u_S, c.command.u_S);
  EXPECT_FALSE(g.command.hold);
}

TEST(Channels, ASlaveStateArrivesWithEveryField) {
  StateMessage s;
  s.header = make_header(kSampleFrame);
  s.link.session = 9;
  s.link.seq = 3;
  s.reading.t = 1.5;
  s.reading.sequence = 1500;
  s.reading.p_ST = Vec3(1e-6, 2e-6, 3e-6);
  s.reading.v_ST = Vec3(1e-9, 0, -1e-9);
  s.reading.f_T_S = Vec3(1e-9, -2e-9, -80e-9);
  s.reading.bridge_voltage = 0.25;
  s.reading.lateral_voltage = -0.01;
  s.reading.deflection = -10e-9;
  s.reading.lateral_deflection = 1e-10;
  s.reading.in_contact = true;
  s.status_flags = 0x101;
  s.fault = slave::SlaveFault::kProbeBroken;
  s.max_force = 2.5e-6;
  s.peak_force = 1e-7;
  s.indenting = true;
  s.indentation = slave::TipIndentation{4e-6, 5e-6, 0.5e-9, 3e-9};
  s.holding = false;
  s.setpoint_age = 2e-3;
  s.commands_accepted = 100;
  s.commands_rejected = 3;
  const StateMessage g = round_trip("state", s);
  EXPECT_EQ(g.link.session, 9u);
  EXPECT_EQ(g.reading.t, 1.5);
  EXPECT_EQ(g.reading.sequence, 1500u);
  EXPECT_EQ(g.reading.p_ST, s.reading.p_ST);
  EXPECT_EQ(g.reading.v_ST, s.reading.v_ST);
  EXPECT_EQ(g.reading.f_T_S, s.reading.f_T_S);
  EXPECT_EQ(g.reading.bridge_voltage, 0.25);
  EXPECT_EQ(g.reading.lateral_voltage, -0.01);
  EXPECT_EQ(g.reading.deflection, -10e-9);
  EXPECT_EQ(g.reading.lateral_deflection, 1e-10);
  EXPECT_TRUE(g.reading.in_contact);
  EXPECT_EQ(g.status_flags, 0x101u);
  EXPECT_EQ(g.fault, slave::SlaveFault::kProbeBroken);
  EXPECT_EQ(g.max_force, 2.5e-6);
  EXPECT_EQ(g.peak_force, 1e-7);
  EXPECT_TRUE(g.indenting);
  EXPECT_EQ(g.indentation.x0, 4e-6);
  EXPECT_EQ(g.indentation.contact_radius, 3e-9);
  EXPECT_FALSE(g.holding);
  EXPECT_EQ(g.setpoint_age, 2e-3);
  EXPECT_EQ(g.commands_accepted, 100u);
  EXPECT_EQ(g.commands_rejected, 3u);
}

TEST(Channels, TheStationConfigurationReachesALateJoiner) {
  const DomainParams p = test::test_domain("config");
  Domain a(p);
  Writer<StationConfigMessage> w(a);
  StationConfigMessage c;
  c.header = make_header(kSampleFrame);
  c.session = 5;
  c.surface = "synthetic:tips,xres=128";
  c.surface_format = "synthetic";
  c.scan_xres = 128;
  c.rate_hz = 1000.0;
  c.range_min = Vec3(-5e-6, -5e-6, -4e-6);
  c.range_max = Vec3(15e-6, 15e-6, 6e-6);
  c.max_force = 2.2e-6;
  c.surface_channel = 3;
  c.kz = 0.42;
  c.tip_radius = 30e-9;
  ASSERT_TRUE(w.write(c));
  // Transient-local: a reader made after the write still gets it.
  Domain b(p);
  Reader<StationConfigMessage> r(b);
  StationConfigMessage g;
  ASSERT_TRUE(test::eventually([&] { return r.take(g); }));
  EXPECT_EQ(g.session, 5u);
  EXPECT_EQ(g.surface, "synthetic:tips,xres=128");
  EXPECT_EQ(g.surface_format, "synthetic");
  EXPECT_EQ(g.scan_xres, 128u);
  EXPECT_EQ(g.range_min, c.range_min);
  EXPECT_EQ(g.range_max, c.range_max);
  EXPECT_EQ(g.max_force, 2.2e-6);
  EXPECT_EQ(g.surface_channel, 3);
  EXPECT_EQ(g.kz, 0.42);
  EXPECT_EQ(g.tip_radius, 30e-9);
}

// Every field of the master's messages, the request and the wrench crosses
// as it was written (each walks its field list both ways).
TEST(Channels, TheMastersMessagesArriveWithEveryField) {
  MasterStateMessage m;
  m.header = make_header(kDeviceFrame);
  m.session = 11;
  m.tick = 12;
  m.t = 0.125;
  m.p_DM = Vec3(1e-3, 2e-3, 3e-3);
  m.v_DM = Vec3(-1e-2, 0.0, 1e-2);
  m.f_DM = Vec3(0.1, 0.2, -0.3);
  m.p_ST_ref = Vec3(1e-6, 2e-6, -3e-9);
  m.buttons = 3;
  m.forces_enabled = true;
  m.control_status = 2;
  m.control_flags = 0x41;
  m.passivity_energy = -1e-4;
  m.rtt_p50 = 50e-6;
  m.rtt_p99 = 120e-6;
  m.link_losses = 4;
  const MasterStateMessage g = round_trip("masterstate", m);
  EXPECT_STREQ(g.header.frame_id, "device");
  EXPECT_EQ(g.session, 11u);
  EXPECT_EQ(g.tick, 12u);
  EXPECT_EQ(g.t, 0.125);
  EXPECT_EQ(g.p_DM, m.p_DM);
  EXPECT_EQ(g.v_DM, m.v_DM);
  EXPECT_EQ(g.f_DM, m.f_DM);
  EXPECT_EQ(g.p_ST_ref, m.p_ST_ref);
  EXPECT_EQ(g.buttons, 3u);
  EXPECT_TRUE(g.forces_enabled);
  EXPECT_EQ(g.control_status, 2u);
  EXPECT_EQ(g.control_flags, 0x41u);
  EXPECT_EQ(g.passivity_energy, -1e-4);
  EXPECT_EQ(g.rtt_p50, 50e-6);
  EXPECT_EQ(g.rtt_p99, 120e-6);
  EXPECT_EQ(g.link_losses, 4u);

  MasterConfigMessage c;
  c.header = make_header(kDeviceFrame);
  c.session = 13;
  c.device = "scripted";
  c.device_model = "touch";
  c.rate_hz = 1000.0;
  c.architecture = "position-force";
  c.position_scale = 1e-6;
  c.force_scale = 5e6;
  c.passivity = true;
  c.link_timeout = 0.02;
  const MasterConfigMessage gc = round_trip("masterconfig", c);
  EXPECT_EQ(gc.session, 13u);
  EXPECT_EQ(gc.device, "scripted");
  EXPECT_EQ(gc.device_model, "touch");
  EXPECT_EQ(gc.rate_hz, 1000.0);
  EXPECT_EQ(gc.architecture, "position-force");
  EXPECT_EQ(gc.position_scale, 1e-6);
  EXPECT_EQ(gc.force_scale, 5e6);
  EXPECT_TRUE(gc.passivity);
  EXPECT_EQ(gc.link_timeout, 0.02);

  RequestMessage r;
  r.header = make_header(kSampleFrame);
  r.session = 14;
  r.seq = 15;
  r.code = RequestCode::kRelease;
  const RequestMessage gr = round_trip("request", r);
  EXPECT_EQ(gr.session, 14u);
  EXPECT_EQ(gr.seq, 15u);
  EXPECT_EQ(gr.code, RequestCode::kRelease);

  WrenchStampedMessage w;
  w.header = make_header(kSampleFrame);
  w.force = Vec3(1e-9, -2e-9, 3e-9);
  w.torque = Vec3(4.0, 5.0, -6.0);
  const WrenchStampedMessage gw = round_trip("wrench", w);
  EXPECT_STREQ(gw.header.frame_id, "sample");
  EXPECT_EQ(gw.force, w.force);
  EXPECT_EQ(gw.torque, w.torque);
}

TEST(Channels, AStreamReaderKeepsOnlyTheNewestSample) {
  const DomainParams p = test::test_domain("keeplast");
  Domain a(p);
  Domain b(p);
  Writer<PointStampedMessage> w(a);
  Reader<PointStampedMessage> r(b);
  ASSERT_TRUE(test::eventually([&] { return w.matched() > 0 && r.matched() > 0; }));
  for (int i = 1; i <= 5; ++i) {
    PointStampedMessage m;
    m.header = make_header(kSampleFrame);
    m.point = Vec3(i, 0, 0);
    ASSERT_TRUE(w.write(m));
  }
  PointStampedMessage g;
  ASSERT_TRUE(test::eventually([&] { return r.take(g); }));
  EXPECT_EQ(g.point.x(), 5.0);  // the 4 older ones were replaced, as a 1 kHz stream wants
  EXPECT_FALSE(r.take(g));
}

TEST(Channels, AListenerRunsForEachArrival) {
  const DomainParams p = test::test_domain("listener");
  Domain a(p);
  Domain b(p);
  std::atomic<int> got{0};
  std::atomic<Reader<RequestMessage>*> reader{nullptr};
  auto r = std::make_unique<Reader<RequestMessage>>(b, [&] {
    RequestMessage m;
    Reader<RequestMessage>* const rr = reader.load();
    while (rr != nullptr && rr->take(m)) got.fetch_add(static_cast<int>(m.code));
  });
  reader.store(r.get());
  Writer<RequestMessage> w(a);
  ASSERT_TRUE(test::eventually([&] { return w.matched() > 0; }));
  RequestMessage m;
  m.code = RequestCode::kStop;
  ASSERT_TRUE(w.write(m));
  m.code = RequestCode::kRelease;
  ASSERT_TRUE(w.write(m));
  EXPECT_TRUE(test::eventually([&] { return got.load() == 5; })) << got.load();
  reader.store(nullptr);
}

TEST(Channels, AFrameIdTooLongIsTruncatedNotOverrun) {
  PointStampedMessage m;
  std::memset(m.header.frame_id, 'x', kFrameIdCapacity);  // no NUL at all
  const PointStampedMessage g = round_trip("frame", m);
  EXPECT_EQ(std::strlen(g.header.frame_id), kFrameIdCapacity - 1);
}

}  // namespace
}  // namespace telenano::net
