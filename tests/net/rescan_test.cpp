// Rescans over DDS: the master holds its operator and asks; the station holds
// its stage, images the window of its world as it is now, keeps the hold as
// long as the scan took on its clock and answers with the image; the
// master's picture takes it. Malformed requests are refused and counted.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "net_fixture.hpp"
#include "telenano/core/alloc_guard.hpp"
#include "telenano/net/master_rescans.hpp"
#include "telenano/net/rescan_validator.hpp"
#include "telenano/net/watcher.hpp"
#include "telenano/surface/write_gsf.hpp"

namespace telenano::net {
namespace {

RescanRequestMessage good_request(std::uint64_t id) {
  RescanRequestMessage m;
  m.header = make_header(kSampleFrame);
  m.session = 5;
  m.id = id;
  m.x0 = 100e-9;
  m.y0 = 200e-9;
  m.width = m.height = 300e-9;
  m.px = 64;
  m.line_rate = 8.0;
  m.reason = "test";
  return m;
}

RescanLimits limits_2um() {
  RescanLimits l;
  l.scan_xreal = l.scan_yreal = 2e-6;
  return l;
}

TEST(RescanValidator, RefusesMalformedNonFiniteOutOfRangeForeignStaleAndBusyRequests) {
  RescanValidator v(limits_2um());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t id = 0;
  EXPECT_EQ(v.check(good_request(++id), 0, 0), RescanVerdict::kDone);
  RescanRequestMessage m = good_request(++id);
  std::strcpy(m.header.frame_id, "device");
  EXPECT_EQ(v.check(m, 0, 0), RescanVerdict::kMalformed);
  m = good_request(0);  // id 0
  EXPECT_EQ(v.check(m, 0, 0), RescanVerdict::kMalformed);
  m = good_request(++id);
  m.x0 = nan;
  EXPECT_EQ(v.check(m, 0, 0), RescanVerdict::kNonFinite);
  m = good_request(++id);
  m.line_rate = std::numeric_limits<double>::infinity();
  EXPECT_EQ(v.check(m, 0, 0), RescanVerdict::kNonFinite);
  m = good_request(++id);
  m.x0 = 1.8e-6;  // 1.8 + 0.3 um: past the 2 um scan
  EXPECT_EQ(v.check(m, 0, 0), RescanVerdict::kOutOfRange);
  m = good_request(++id);
  m.width = -300e-9;
  EXPECT_EQ(v.check(m, 0, 0), RescanVerdict::kOutOfRange);
  m = good_request(++id);
  m.px = 0;
  EXPECT_EQ(v.check(m, 0, 0), RescanVerdict::kOutOfRange);
  m = good_request(++id);
  m.px = 4096;
  EXPECT_EQ(v.check(m, 0, 0), RescanVerdict::kOutOfRange);
  m = good_request(++id);
  m.height = 2e-6;
  m.y0 = 0.0;
  m.width = 10e-9;  // 64 columns over 10 nm: 12800 rows
  EXPECT_EQ(v.check(m, 0, 0), RescanVerdict::kOutOfRange);
  m = good_request(++id);
  m.line_rate = 0.01;  // 65 lines at 0.01 Hz: past the 600 s a hold may last
  EXPECT_EQ(v.check(m, 0, 0), RescanVerdict::kOutOfRange);
  EXPECT_EQ(v.check(good_request(++id), 6, 0), RescanVerdict::kForeign);  // the station follows master 6
  EXPECT_EQ(v.check(good_request(1), 5, 0), RescanVerdict::kStale);
  EXPECT_EQ(v.check(good_request(++id), 5, 4), RescanVerdict::kBusy);
  EXPECT_EQ(v.check(good_request(++id), 5, 3), RescanVerdict::kDone);
  const RescanCounts c = v.counts();
  EXPECT_EQ(c.accepted, 2u);
  EXPECT_EQ(c.malformed, 2u);
  EXPECT_EQ(c.non_finite, 2u);
  EXPECT_EQ(c.out_of_range, 6u);
  EXPECT_EQ(c.foreign, 1u);
  EXPECT_EQ(c.stale, 1u);
  EXPECT_EQ(c.busy, 1u);
  EXPECT_EQ(c.refused(), 13u);
  EXPECT_NEAR(rescan_seconds(64, 300e-9, 300e-9, 8.0), 65.0 / 8.0, 1e-12);
}

TEST(RescanValidator, AnImageIsTakenOnlyWhenItsSizeAndHeightsAreConsistent) {
  RescanResultMessage m;
  m.x0 = 100e-9;
  m.y0 = 100e-9;
  m.width = m.height = 300e-9;
  m.xres = 16;
  m.yres = 8;
  m.heights.assign(16 * 8, 1e-9f);
  EXPECT_TRUE(valid_rescan_image(m, 2e-6, 2e-6));
  const surface::HeightMap h = rescan_image(m);
  EXPECT_EQ(h.xres, 16u);
  EXPECT_EQ(h.yres, 8u);
  EXPECT_EQ(h.xreal, 300e-9);
  RescanResultMessage bad = m;
  bad.heights.pop_back();
  EXPECT_FALSE(valid_rescan_image(bad, 2e-6, 2e-6));
  bad = m;
  bad.heights[3] = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(valid_rescan_image(bad, 2e-6, 2e-6));
  // NaN: no height there (the tip had lost the surface); the image takes its lowest, untracked.
  RescanResultMessage gap = m;
  gap.heights[3] = std::numeric_limits<float>::quiet_NaN();
  gap.heights[4] = 0.5e-9f;
  EXPECT_TRUE(valid_rescan_image(gap, 2e-6, 2e-6));
  std::vector<std::uint8_t> tracked;
  const surface::HeightMap g = rescan_image(gap, &tracked);
  ASSERT_EQ(tracked.size(), 16u * 8u);
  EXPECT_EQ(tracked[3], 0);
  EXPECT_EQ(tracked[4], 1);
  EXPECT_EQ(g.data[3], 0.5e-9f);
  bad.heights.assign(16 * 8, std::numeric_limits<float>::quiet_NaN());
  EXPECT_FALSE(valid_rescan_image(bad, 2e-6, 2e-6)) << "no height at all";
  bad = m;
  bad.x0 = 1.9e-6;
  EXPECT_FALSE(valid_rescan_image(bad, 2e-6, 2e-6));
  bad = m;
  bad.status = static_cast<std::uint8_t>(RescanVerdict::kOutOfRange);
  EXPECT_FALSE(valid_rescan_image(bad, 2e-6, 2e-6));
  bad = m;
  bad.xres = 4;
  bad.heights.resize(4 * 8);
  EXPECT_FALSE(valid_rescan_image(bad, 2e-6, 2e-6));
}

TEST(RescanValidator, TheMessagesCrossDdsWholeTheReasonCutToItsBound) {
  const DomainParams dp = test::test_domain("rescan_wire");
  Domain a(dp), b(dp);
  Writer<RescanRequestMessage> qw(a);
  Reader<RescanRequestMessage> qr(b);
  Writer<RescanResultMessage> rw(b);
  Reader<RescanResultMessage> rr(a);
  ASSERT_TRUE(test::eventually([&] { return qw.matched() > 0 && rw.matched() > 0; }));
  RescanRequestMessage q = good_request(3);
  q.reason = std::string(100, 'r');
  ASSERT_TRUE(qw.write(q));
  RescanRequestMessage q2;
  ASSERT_TRUE(test::eventually([&] { return qr.take(q2); }));
  EXPECT_EQ(q2.reason, std::string(kRescanReasonCapacity - 1, 'r'));
  EXPECT_EQ(q2.x0, q.x0);
  EXPECT_EQ(q2.px, q.px);
  RescanResultMessage r;
  r.id = 3;
  r.xres = 9;
  r.yres = 8;
  for (int i = 0; i < 72; ++i) r.heights.push_back(1e-9f * static_cast<float>(i));
  r.largest_move = 4e-9;
  ASSERT_TRUE(rw.write(r));
  RescanResultMessage r2;
  ASSERT_TRUE(test::eventually([&] { return rr.take(r2); }));
  EXPECT_EQ(r2.heights, r.heights);
  EXPECT_EQ(r2.xres, 9u);
  EXPECT_EQ(r2.largest_move, 4e-9);
}

// A flat 2 x 2 um substrate with a 25 nm gold sphere at (1, 1) um; the tip
// starts well away from it, 50 nm above the flat.
struct SphereWorld {
  std::filesystem::path flat = telenano::test::temp_path("rescan-net-flat.gsf");
  SphereWorld() { surface::write_gsf_file(flat, surface::make_height_map(128, 128, 2e-6, 2e-6)); }
  ~SphereWorld() { std::filesystem::remove(flat); }
  SlaveStationParams station(const Vec3& start) const {
    SlaveStationParams p = test::touch_station(120.0);
    p.stack.surface = flat.string();
    p.stack.objects.spheres.push_back({Vec3(1e-6, 1e-6, 0.0), 25e-9, "gold"});
    p.stack.start = runtime::StartPoint::kGiven;
    p.stack.start_xyz = start;
    return p;
  }
};

// Raw requests from a second participant; returns the station's answer.
RescanResultMessage ask(Writer<RescanRequestMessage>& w, Reader<RescanResultMessage>& r,
                        const RescanRequestMessage& m) {
  EXPECT_TRUE(w.write(m));
  RescanResultMessage out;
  EXPECT_TRUE(test::eventually([&] { return r.take(out) && out.id == m.id; }, 60.0)) << "request " << m.id;
  return out;
}

TEST(Rescan, AMasterAsksOverDdsTheStationHoldsImagesAndAnswersAndThePictureHasTheSphereWithinAPixel) {
  ASSERT_TRUE(alloc_hook_installed());
  SphereWorld world;
  const DomainParams dp = test::test_domain("rescan");
  Domain station_domain(dp), master_domain(dp), test_domain(dp);
  SlaveStation station(station_domain, world.station(Vec3(0.4e-6, 0.4e-6, 50e-9)));
  station.start();
  MasterStationParams mp;
  mp.stack.device = "virtual";  // holds still
  mp.stack.session.realtime = false;
  mp.stack.session.duration = 120.0;
  mp.connect_timeout = 20.0;
  mp.rescans = true;
  mp.rescan.px = 32;          // 9.4 nm pixels over 300 nm
  mp.rescan.line_rate = 8.0;  // 33 lines: 4.1 s
  MasterStation master(master_domain, mp);
  ASSERT_NE(master.rescans(), nullptr);
  master.start();
  const Vec3 truth = station.objects().spheres[0].centre_S;
  // The sphere off the window's centre, so that the window is not symmetric about it.
  const imaging::ScanWindow w = master.rescans()->window_around(truth.x() + 40e-9, truth.y() - 30e-9);
  EXPECT_EQ(master.request_rescan(w, "sphere"), 1u);
  ASSERT_TRUE(test::eventually([&] { return master.rescans()->rescans().size() == 1; }, 120.0));
  ASSERT_TRUE(test::eventually([&] { return !master.rescans()->busy(); }));
  const MasterRescan r = master.rescans()->rescans()[0];
  std::printf("rescan: %s, %u x %u px, %.3f s scanned, master held %.3f s; %zu found\n", r.status.c_str(), r.xres,
              r.yres, r.seconds, r.held_s, r.update.detected);
  EXPECT_EQ(r.status, "done");
  EXPECT_EQ(r.xres, 32u);
  EXPECT_EQ(r.yres, 32u);
  EXPECT_NEAR(r.seconds, 33.0 / 8.0, 1e-9);
  EXPECT_NEAR(r.window.x0, w.x0, 1e-15);
  // The master held its operator from the request to the image (its loop
  // time, which a loaded machine's missed ticks shorten: not compared with
  // the station's).
  EXPECT_GT(r.held_s, 0.0);
  const imaging::Picture pic = master.rescans()->picture();
  ASSERT_EQ(pic.scene().spheres.size(), 1u);
  const Vec3 seen = pic.scene().spheres[0].centre_S;
  const double px = w.width / 32.0;
  std::printf("picture's sphere %.2f, %.2f nm off the station's (pixel %.2f nm)\n", (seen.x() - truth.x()) * 1e9,
              (seen.y() - truth.y()) * 1e9, px * 1e9);
  EXPECT_NEAR(seen.x(), truth.x(), px);
  EXPECT_NEAR(seen.y(), truth.y(), px);
  EXPECT_EQ(r.update.detected, 1u);
  EXPECT_EQ(r.update.appeared, 0u);  // paired with the known one
  EXPECT_EQ(r.update.vanished, 0u);
  // The station: one hold, as long as the scan on its clock (1 ms ticks).
  SlaveStationStats s = station.stats();
  EXPECT_EQ(s.rescans, 1u);
  EXPECT_EQ(s.rescan_holds, 1u);
  EXPECT_EQ(s.rescan_requests.accepted, 1u);
  EXPECT_GE(static_cast<double>(s.rescan_held_ticks) * 1e-3, r.seconds - 1e-9);
  EXPECT_FALSE(s.rescanning);

  // Malformed requests from a stranger's raw writer: refused, counted, answered.
  Writer<RescanRequestMessage> raw(test_domain);
  Reader<RescanResultMessage> answers(test_domain);
  ASSERT_TRUE(test::eventually([&] { return raw.matched() >= 1 && answers.matched() >= 1; }));
  RescanRequestMessage m;
  m.header = make_header(kSampleFrame);
  m.session = master.remote().session();  // as if the followed master asked
  m.id = 100;
  m.x0 = std::numeric_limits<double>::quiet_NaN();
  m.y0 = 0.0;
  m.width = m.height = 300e-9;
  m.px = 32;
  m.line_rate = 8.0;
  EXPECT_EQ(ask(raw, answers, m).status, static_cast<std::uint8_t>(RescanVerdict::kNonFinite));
  m.id = 101;
  m.x0 = 1.9e-6;  // the window leaves the 2 um scan
  EXPECT_EQ(ask(raw, answers, m).status, static_cast<std::uint8_t>(RescanVerdict::kOutOfRange));
  m.id = 102;
  m.x0 = 0.0;
  m.px = 0;
  EXPECT_EQ(ask(raw, answers, m).status, static_cast<std::uint8_t>(RescanVerdict::kOutOfRange));
  s = station.stats();
  EXPECT_EQ(s.rescan_requests.non_finite, 1u);
  EXPECT_EQ(s.rescan_requests.out_of_range, 2u);
  EXPECT_EQ(s.rescan_holds, 1u) << "a refused request holds nothing";
  // The station runs on, its loop still allocation-free.
  const std::uint64_t ticks = s.ticks;
  EXPECT_TRUE(test::eventually([&] { return station.stats().ticks > ticks + 50; }));
  EXPECT_TRUE(station.running());
  master.stop();
  station.stop();
  EXPECT_EQ(station.loop_allocations(), 0u);
}

TEST(Rescan, AfterAPushTheStationsImageShowsTheSphereWhereItWent) {
  SphereWorld world;
  // The tip's side 1 nm from the sphere, as the station's push test has it.
  const double dz = 30e-9 + 2e-9 - 25e-9, dx = std::sqrt(56e-9 * 56e-9 - dz * dz);
  SlaveStationParams p = world.station(Vec3(1e-6 - dx, 1e-6, 2e-9));
  p.stack.afm.interaction.friction_coefficient = 0.0;
  const DomainParams dp = test::test_domain("rescan_push");
  Domain station_domain(dp), test_domain(dp);
  SlaveStation station(station_domain, p);
  Writer<CommandMessage> commands(test_domain);
  Writer<RescanRequestMessage> requests(test_domain);
  Reader<RescanResultMessage> results(test_domain);
  Watcher watcher(test_domain);
  ASSERT_TRUE(
      test::eventually([&] { return commands.matched() > 0 && requests.matched() > 0 && results.matched() > 0; }));
  const Vec3 o = station.afm().parameters().stage.coarse.position;
  imaging::Picture picture(station.scan(), station.objects(), 0.0);
  station.start();
  auto sphere_x = [&] {
    const WatchStats w = watcher.stats();
    return w.objects.size() == 1 ? w.objects.states().begin()->second.end0_S.x() : 0.0;
  };
  ASSERT_TRUE(test::eventually([&] { return sphere_x() > 0.0; }));
  const double x0 = sphere_x();
  // A master moving the tip 0.1 nm a millisecond along +x until the sphere went 40 nm.
  std::uint64_t seq = 0;
  for (int i = 0; i < 60000 && sphere_x() - x0 < 40e-9; ++i) {
    CommandMessage m;
    m.header = make_header(kSampleFrame);
    m.link.session = 77;
    m.link.seq = ++seq;
    m.link.sent_ns = monotonic_ns();
    m.command.p_ST_ref = o + Vec3(1e-10 * std::min(i, 600), 0.0, 0.0);
    m.command.hold = false;
    ASSERT_TRUE(commands.write(m));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  // The commands stop: the station holds (link loss) and so does the sphere.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const Vec3 truth = watcher.stats().objects.states().begin()->second.end0_S;
  ASSERT_GT(truth.x() - x0, 30e-9);
  RescanRequestMessage q = good_request(1);
  q.session = 77;  // the master followed
  q.x0 = 1e-6 - 150e-9;
  q.y0 = 1e-6 - 150e-9;
  q.px = 32;
  const RescanResultMessage r = ask(requests, results, q);
  ASSERT_EQ(r.status, 0);
  ASSERT_TRUE(valid_rescan_image(r, 2e-6, 2e-6));
  std::vector<std::uint8_t> tracked;
  const surface::HeightMap image = rescan_image(r, &tracked);
  const imaging::RescanUpdate u = picture.apply_rescan(image, rescan_window(r), r.t_start + r.seconds, &tracked);
  ASSERT_EQ(picture.scene().spheres.size(), 1u);
  const Vec3 seen = picture.scene().spheres[0].centre_S;
  const double px = q.width / 32.0;
  std::printf("pushed %.1f nm; the image's sphere %.2f, %.2f nm off the station's (pixel %.2f nm)\n",
              (truth.x() - x0) * 1e9, (seen.x() - truth.x()) * 1e9, (seen.y() - truth.y()) * 1e9, px * 1e9);
  EXPECT_EQ(u.moved, 1u);
  EXPECT_EQ(u.untracked, static_cast<std::size_t>(std::count(tracked.begin(), tracked.end(), 0)));
  EXPECT_EQ(r.moved, 1u) << "the station's own picture saw it too";
  EXPECT_NEAR(seen.x(), truth.x(), px);
  EXPECT_NEAR(seen.y(), truth.y(), px);
  station.stop();
}

}  // namespace
}  // namespace telenano::net
