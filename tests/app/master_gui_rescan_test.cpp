// `telenano master --gui` in process: the GUI (GuiApp, headless on EGL)
// drives a master station over DDS on 127.0.0.1 as its external session,
// against a slave station in the same process. The scripted hand pushes a
// sphere on the station; the view keeps drawing it where the picture last
// imaged it; "Rescan around the pushed object" in the Rescan panel asks the
// station (MasterRescans' hold, request and fade, polled on the GUI's
// thread), and the picture takes the station's image: the sphere where the
// station has it, within a pixel. A request the station refuses is listed
// with its refusal.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../gui/gui_harness.hpp"
#include "../net/net_fixture.hpp"
#include "../viewer/gl_context.hpp"
#include "master_gui_session.hpp"
#include "telenano/gui/gui_app.hpp"

namespace telenano::app {
namespace {

constexpr const char* kRoughWafer = "synthetic:rough,xres=128,yres=128,xreal=2e-6,yreal=2e-6,rms=0.15e-9";

// The station of the GUI's push test (gui_harness.hpp): a gold sphere at
// (1, 1) um on a polished 2 x 2 um wafer, the tip 1 nm from its side, apex 8 nm up.
net::SlaveStationParams push_station() {
  net::SlaveStationParams p = net::test::touch_station(180.0);
  p.stack.surface = kRoughWafer;
  p.stack.objects.spheres.push_back({Vec3(1e-6, 1e-6, 0.0), 25e-9, "gold"});
  const double dz = 30e-9 + 8e-9 - 25e-9, dx = std::sqrt(56e-9 * 56e-9 - dz * dz);
  p.stack.start = runtime::StartPoint::kGiven;
  p.stack.start_xyz = Vec3(1e-6 - dx, 1e-6, 8e-9);
  return p;
}

// The scripted hand: 30 mm along +x from 0.2 s to 0.5 s (alpha_p = 1e-6:
// 30 nm at the tip), then held; rescans polled by the GUI.
net::MasterStationParams push_master() {
  net::MasterStationParams p;
  p.stack.device = "scripted";
  p.stack.session.realtime = false;
  p.stack.session.duration = 180.0;
  const Vec3 along(30e-3, 0.0, 0.0);
  p.stack.waypoints = {{0.0, Vec3::Zero(), master::kButtonDeadman},
                       {0.2, Vec3::Zero(), master::kButtonDeadman},
                       {0.5, along, master::kButtonDeadman},
                       {170.0, along, master::kButtonDeadman}};
  p.connect_timeout = 20.0;
  p.publish_state = false;  // the GUI reads the session's snapshots
  p.rescans = true;
  p.poll_rescans = false;     // the GUI's thread polls them
  p.rescan.px = 64;           // 4.7 nm pixels over 300 nm
  p.rescan.line_rate = 32.0;  // 65 lines: about 2 s
  return p;
}

TEST(MasterGuiRescan, ARescanAskedInThePanelComesBackFromTheStationWithThePushedSphereWhereItWent) {
  TELENANO_REQUIRE_GL();
  gui::test::GuiHarness h;
  const net::DomainParams dp = net::test::test_domain("master_gui_rescan");
  net::Domain station_domain(dp), master_domain(dp);
  net::SlaveStation station(station_domain, push_station());
  station.start();
  net::MasterStation master(master_domain, push_master());
  MasterGuiSession view(master, "", "test domain");
  ASSERT_NE(view.rescans(), nullptr);
  gui::GuiOptions o;
  o.external_session = &view;
  gui::GuiApp app(gui::test::small_gui_settings(), o);
  ASSERT_TRUE(app.error().empty()) << app.error();
  ASSERT_NE(app.rescans(), nullptr) << "the Rescan panel shows over DDS";
  const gui::GuiRescans& rescans = *app.rescans();
  EXPECT_EQ(app.rescan_settings().px, 64u) << "the panel shows the master's settings";
  h.frame(app);
  ASSERT_EQ(app.scene().objects.size(), 1u);
  const double x0 = app.scene().objects[0].a_S.x();

  // The push on the station; the picture's sphere stays.
  const auto live_x = [&] { return view.objects().spheres.at(0).centre_S.x(); };
  ASSERT_TRUE(gui::test::eventually([&] { return live_x() - x0 > 20e-9 && master.session().latest().t > 1.5; },
                                    [&] { h.frame(app); }))
      << "the station's sphere is at " << 1e9 * (live_x() - x0) << " nm from its start";
  h.frame(app);
  EXPECT_EQ(app.scene().objects[0].a_S.x(), x0) << "the view draws the sphere as last imaged";
  EXPECT_EQ(view.pushed_object(), 0);

  // "Rescan around the pushed object": held, asked, imaged on the station, released.
  gui::test::press(h, app, "Rescan");  // the header opens
  gui::test::press(h, app, "Rescan around the pushed object");
  ASSERT_TRUE(app.error().empty()) << app.error();
  ASSERT_TRUE(
      gui::test::eventually([&] { return app.rescan_list().size() == 1 && !rescans.busy(); }, [&] { h.frame(app); }));
  h.frame(app);
  const gui::GuiRescanRecord r = app.rescan_list()[0];  // a copy: the list grows below
  std::printf("rescan: %s, %zu x %zu px, %.3f s on the station\n", r.status.c_str(), r.xres, r.yres, r.seconds);
  ASSERT_TRUE(r.done()) << r.status;
  EXPECT_EQ(r.reason, "object 1");
  EXPECT_EQ(r.xres, 64u);
  EXPECT_NEAR(r.seconds, 65.0 / 32.0, 1e-9);
  EXPECT_EQ(r.update.detected, 1u);
  EXPECT_EQ(r.update.moved, 1u);
  ASSERT_NE(r.height, nullptr);
  EXPECT_EQ(app.newest_rescan_image(), r.height.get());
  const imaging::Picture& pic = rescans.picture();
  ASSERT_EQ(pic.scene().spheres.size(), 1u);
  const Vec3 seen = pic.scene().spheres[0].centre_S;
  const Vec3 truth = view.objects().spheres[0].centre_S;  // held still since (the hand holds)
  const double pixel = r.window.width / 64.0;
  std::printf("sphere pushed %.1f nm; the picture's %.2f, %.2f nm off the station's (pixel %.2f nm)\n",
              1e9 * (truth.x() - x0), 1e9 * (seen.x() - truth.x()), 1e9 * (seen.y() - truth.y()), 1e9 * pixel);
  EXPECT_GT(seen.x() - x0, 20e-9) << "the picture's sphere moved";
  EXPECT_NEAR(seen.x(), truth.x(), pixel) << "to where the station has it";
  EXPECT_NEAR(seen.y(), truth.y(), pixel);
  ASSERT_EQ(app.scene().objects.size(), 1u);
  EXPECT_EQ(app.scene().objects[0].a_S, seen) << "the view draws the picture's sphere";
  // The renderer holds the station's image in the window: the picture's substrate.
  const gui::test::PictureHeld held = gui::test::picture_held(app, pic, view.scan());
  EXPECT_GT(held.differs, 1e-11) << "the station's image changed the substrate somewhere";
  EXPECT_LT(held.worst, 1e-15);

  // The Tip panel takes the station's image: the blind estimate on it.
  gui::TipFields& tip = app.tip_fields();
  tip.source = gui::TipSource::kRescan;
  tip.tip_px = 9;  // 42 nm across on the rescan's 4.69 nm pixels
  gui::test::press(h, app, "Tip");
  ASSERT_TRUE(gui::test::job_succeeds(h, app, "Estimate tip"));
  const std::optional<gui::TipEstimate>& est = app.tip_worker().estimate();
  ASSERT_TRUE(est.has_value());
  EXPECT_EQ(est->source, "the newest rescan");
  EXPECT_EQ(est->tip.xres, 9u);
  EXPECT_EQ(est->tip.xreal, 9.0 * r.height->dx()) << "on the station's image's pixels";

  // A scan the station refuses: 513 lines at 0.5 Hz, past the 600 s a hold may last.
  runtime::RescanSettings slow = app.rescan_settings();
  slow.px = 512;
  slow.line_rate = 0.5;
  ASSERT_TRUE(app.set_rescan_settings(slow)) << app.error();
  gui::test::press(h, app, "Rescan around the tip");
  ASSERT_TRUE(
      gui::test::eventually([&] { return app.rescan_list().size() == 2 && !rescans.busy(); }, [&] { h.frame(app); }));
  const gui::GuiRescanRecord& refused = app.rescan_list()[1];
  EXPECT_EQ(refused.status, "out-of-range");
  EXPECT_EQ(refused.height, nullptr);
  EXPECT_NE(gui::rescan_line(refused, app.rescan_stack()).find("out-of-range"), std::string::npos);
  EXPECT_EQ(app.newest_rescan_image(), r.height.get()) << "the newest image is the done one's";
  EXPECT_EQ(station.stats().rescans, 1u) << "the refused request imaged nothing";
  // The panel's settings out of the station's bound are refused here.
  slow.px = 1024;
  EXPECT_FALSE(app.set_rescan_settings(slow));
  EXPECT_NE(app.error().find("rescan.px"), std::string::npos) << app.error();
  // And those MasterRescans refuses: the old ones stay.
  slow.px = 64;
  slow.line_rate = 0.0;
  EXPECT_FALSE(app.set_rescan_settings(slow));
  EXPECT_NE(app.error().find("rescan.line_rate"), std::string::npos) << app.error();
  EXPECT_EQ(master.rescans()->params().line_rate, 0.5);
  EXPECT_EQ(master.rescans()->params().px, 512u);
  runtime::RescanPolicy drifting = app.rescan_policy();
  drifting.compensate_drift = true;  // without reference rescans
  EXPECT_FALSE(app.set_rescan_policy(drifting));
  EXPECT_NE(app.error().find("--compensate-drift"), std::string::npos) << app.error();
  EXPECT_FALSE(master.rescans()->params().compensate_drift);
  master.stop();
  station.stop();
}

}  // namespace
}  // namespace telenano::app
