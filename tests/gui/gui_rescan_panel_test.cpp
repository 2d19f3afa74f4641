// The Rescan panel as the operator works it, in a headless ImGui frame on
// EGL with the GUI's own session running: after a push the view still shows
// the picture (the sphere where it was last imaged, the region it left
// stale); a rescan through the panel's button brings the sphere, the heights
// and the age up to date; a rectangle dragged in the 2-D view is the window
// the stage scans; "Compensate drift" feeds the drift the reference rescans
// measure forward to the stage.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../viewer/gl_context.hpp"
#include "gui_harness.hpp"
#include "telenano/gui/gui_app.hpp"

namespace telenano::gui {
namespace {

using test::eventually;
using test::GuiHarness;
using test::press;

// Rescans quick enough for a test: 64 px over 300 nm (4.7 nm pixels) at 32
// lines/s, two seconds of loop time.
runtime::RescanSettings quick_rescans() {
  runtime::RescanSettings r;
  r.px = 64;
  r.line_rate = 32.0;
  return r;
}

std::size_t stale_cells(const viewer::AgeGrid& g) {
  return static_cast<std::size_t>(std::count(g.stale.begin(), g.stale.end(), std::uint8_t{1}));
}

// The age grid's cells whose centres lie in the window, as the picture counts them.
std::size_t stale_in(const viewer::AgeGrid& g, const imaging::ScanWindow& w, double xreal, double yreal) {
  std::size_t n = 0;
  for (std::size_t r = 0; r < g.cells_y; ++r) {
    for (std::size_t c = 0; c < g.cells_x; ++c) {
      const double x = (static_cast<double>(c) + 0.5) * xreal / static_cast<double>(g.cells_x);
      const double y = (1.0 - (static_cast<double>(r) + 0.5) / static_cast<double>(g.cells_y)) * yreal;
      const bool in = x >= w.x0 && x <= w.x0 + w.width && y >= w.y0 && y <= w.y0 + w.height;
      n += in && g.stale[r * g.cells_x + c] != 0 ? 1 : 0;
    }
  }
  return n;
}

TEST(GuiRescanPanel, AfterAPushTheRescanButtonBringsThePictureUpToDate) {
  TELENANO_REQUIRE_GL();
  GuiHarness h;
  const GuiSettings s = test::sphere_push_gui_settings();  // 30 nm along +x by 0.5 s
  GuiApp app(s);
  ASSERT_NE(app.stack(), nullptr) << app.error();
  ASSERT_NE(app.rescans(), nullptr) << "the GUI's own session rescans";
  ASSERT_TRUE(app.set_rescan_settings(quick_rescans())) << app.error();
  EXPECT_FALSE(app.show_live_objects()) << "the view shows the picture";
  h.frame(app);
  ASSERT_EQ(app.scene().objects.size(), 1u);
  const double x0 = app.scene().objects[0].a_S.x();
  const runtime::SessionRescans& rescans = *app.session_rescans();
  EXPECT_EQ(stale_cells(app.scene().age), 0u) << "all imaged at the start";

  // The push: the slave's sphere moves, the picture's does not; where it
  // went the picture is stale.
  const auto live_x = [&] { return app.session()->objects().spheres[0].centre_S.x(); };
  ASSERT_TRUE(eventually([&] { return live_x() - x0 > 20e-9 && app.stack()->session().latest().t > 1.5; },
                         [&] { h.frame(app); }))
      << "the sphere is at " << 1e9 * (live_x() - x0) << " nm from its start";
  h.frame(app);
  EXPECT_EQ(app.scene().objects[0].a_S.x(), x0) << "the view draws the sphere as last imaged";
  EXPECT_TRUE(app.scene().objects[0].highlighted) << "the pushed sphere's image";
  EXPECT_TRUE(app.scene().object_paths.empty()) << "the live paths go with the live objects";
  const std::size_t stale_before = stale_cells(app.scene().age);
  EXPECT_GT(stale_before, 0u);
  EXPECT_EQ(rescans.rescanner().rescans().size(), 0u);

  // "Rescan around the pushed object", then frames until the hold is over.
  press(h, app, "Rescan");  // the header opens
  press(h, app, "Rescan around the pushed object");
  ASSERT_TRUE(app.error().empty()) << app.error();
  ASSERT_TRUE(
      eventually([&] { return rescans.rescanner().rescans().size() == 1 && !rescans.busy(); }, [&] { h.frame(app); }));
  h.frame(app);
  const runtime::Rescan& r = rescans.rescanner().rescans()[0];
  EXPECT_EQ(r.reason, "object 1");
  const imaging::Picture& pic = rescans.rescanner().picture();
  ASSERT_EQ(pic.scene().spheres.size(), 1u);
  const Vec3 seen = pic.scene().spheres[0].centre_S;
  const double pixel = r.window.width / static_cast<double>(quick_rescans().px);
  std::printf("sphere pushed %.1f nm; the rescan (%.2f s of hold) sees it %.2f nm from the slave's, %zu stale cells\n",
              1e9 * (live_x() - x0), r.seconds, 1e9 * std::abs(seen.x() - live_x()), stale_before);
  EXPECT_EQ(r.update.detected, 1u);
  EXPECT_EQ(r.update.moved, 1u);
  EXPECT_GT(seen.x() - x0, 20e-9) << "the picture's sphere moved";
  EXPECT_NEAR(seen.x(), live_x(), pixel) << "to where the slave has it";
  // The view's objects are the picture's.
  ASSERT_EQ(app.scene().objects.size(), 1u);
  EXPECT_EQ(app.scene().objects[0].a_S, seen);
  // No stale cell left in the window, but where no line followed the
  // surface (the tip parachuting off the sphere at this quick line rate);
  // the age overlay says so.
  const surface::HeightMap& scan = app.stack()->scan();
  const std::size_t stale_left = stale_in(app.scene().age, r.window, scan.xreal, scan.yreal);
  std::printf("%zu px untracked, %zu stale cells left in the window\n", r.update.untracked, stale_left);
  if (r.update.untracked == 0) {
    EXPECT_EQ(stale_left, 0u);
  }
  EXPECT_LE(stale_left, r.update.untracked);
  EXPECT_LT(stale_cells(app.scene().age), stale_before);
  // The renderer holds the picture's substrate in the window (no dents here).
  ASSERT_EQ(app.dents_shown(), 0u);
  const test::PictureHeld held = test::picture_held(app, pic, scan);
  EXPECT_GT(held.differs, 1e-11) << "the rescan changed the substrate somewhere";
  EXPECT_LT(held.worst, 1e-15);
  // With the live objects: the slave's sphere and its path.
  app.set_show_live_objects(true);
  EXPECT_NEAR(app.scene().objects[0].a_S.x(), app.object_editor().scene().spheres[0].centre_S.x(), 1e-15);
  EXPECT_EQ(app.scene().object_paths.size(), 1u);
}

TEST(GuiRescanPanel, ARectangleDraggedInTheTwoDViewIsTheWindowTheStageScans) {
  TELENANO_REQUIRE_GL();
  GuiHarness h;
  GuiApp app(test::small_gui_settings());
  ASSERT_NE(app.rescans(), nullptr) << app.error();
  runtime::RescanSettings quick = quick_rescans();
  quick.px = 16;
  ASSERT_TRUE(app.set_rescan_settings(quick)) << app.error();
  h.frame(app);
  press(h, app, "Rescan");
  press(h, app, "Rescan a rectangle");
  ASSERT_TRUE(app.rectangle_armed());
  EXPECT_EQ(app.scene().view, viewer::ViewMode::kImage2d) << "the rectangle is chosen on the image";

  // The corners' places on the screen, to the nearest pixel as the mouse gives them.
  const surface::HeightMap& scan = app.stack()->scan();
  const ViewRect v = view_rect(test::kGuiWidth, test::kGuiHeight);
  const viewer::ViewTransform t = app.renderer().view(app.scene(), static_cast<int>(v.w), static_cast<int>(v.h));
  const auto mouse = [&](double x, double y) {
    const viewer::ScreenPoint p = t.project(app.renderer().frame().to_G({x, y, app.renderer().frame().z_ref}));
    GuiInput in;
    in.over_view = true;
    in.left = true;
    in.mouse_x = std::round(v.x + p.x);
    in.mouse_y = std::round(v.y + p.y);
    return in;
  };
  const double ax = 0.30 * scan.xreal, ay = 0.65 * scan.yreal, bx = 0.55 * scan.xreal, by = 0.35 * scan.yreal;
  h.frame(app, mouse(ax, ay));
  h.frame(app, mouse(0.5 * (ax + bx), 0.5 * (ay + by)));
  h.frame(app, mouse(bx, by));
  ASSERT_EQ(app.scene().rects.size(), 1u) << "the rectangle is drawn while dragged";
  GuiInput up = mouse(bx, by);
  up.left = false;
  h.frame(app, up);
  EXPECT_FALSE(app.rectangle_armed());
  EXPECT_TRUE(app.error().empty()) << app.error();
  EXPECT_EQ(app.cursor_D(), Vec3(Vec3::Zero())) << "the drag did not move the device";
  const runtime::SessionRescans& rescans = *app.session_rescans();
  ASSERT_TRUE(
      eventually([&] { return rescans.rescanner().rescans().size() == 1 && !rescans.busy(); }, [&] { h.frame(app); }));
  const runtime::Rescan& r = rescans.rescanner().rescans()[0];
  EXPECT_EQ(r.reason, "rectangle");
  std::printf("window %.2f, %.2f, %.2f x %.2f nm for %.2f, %.2f, %.2f x %.2f nm (a scan pixel %.2f nm)\n",
              1e9 * r.window.x0, 1e9 * r.window.y0, 1e9 * r.window.width, 1e9 * r.window.height, 1e9 * ax, 1e9 * by,
              1e9 * (bx - ax), 1e9 * (ay - by), 1e9 * scan.dx());
  EXPECT_NEAR(r.window.x0, ax, scan.dx());
  EXPECT_NEAR(r.window.y0, by, scan.dy());
  EXPECT_NEAR(r.window.x0 + r.window.width, bx, scan.dx());
  EXPECT_NEAR(r.window.y0 + r.window.height, ay, scan.dy());

  // A click without a drag asks for nothing and says why.
  app.arm_rectangle();
  h.frame(app, mouse(ax, ay));
  GuiInput click = mouse(ax, ay);
  click.left = false;
  h.frame(app, click);
  EXPECT_NE(app.error().find("smaller than two pixels"), std::string::npos) << app.error();
  EXPECT_EQ(rescans.rescanner().rescans().size(), 1u);
  EXPECT_FALSE(rescans.busy());
}

TEST(GuiRescanPanel, CompensateDriftFeedsTheMeasuredDriftForward) {
  TELENANO_REQUIRE_GL();
  GuiHarness h;
  // The tip held still beside a reference sphere while the stage drifts at
  // 1 nm/s on each axis (120 times the default 0.5 nm/min): a few seconds of
  // loop time move it by nanometres, well above the registration's 0.1 nm.
  GuiSettings s = test::sphere_push_gui_settings();
  const Vec3 rate(1e-9, 1e-9, 1e-9);  // [m/s]
  for (std::size_t a = 0; a < 3; ++a) s.stack.afm.stage.axes[a].drift_rate = rate[static_cast<Eigen::Index>(a)];
  s.stack.start_xyz = Vec3(0.5e-6, 0.5e-6, 20e-9);  // away from the sphere, off the surface
  s.stack.waypoints = {{0.0, Vec3::Zero(), master::kButtonDeadman}, {60.0, Vec3::Zero(), master::kButtonDeadman}};
  GuiApp app(s);
  ASSERT_NE(app.rescans(), nullptr) << app.error();
  runtime::RescanSettings quick = quick_rescans();
  quick.px = 32;
  quick.size = 150e-9;  // 4.7 nm pixels, about 1 s a rescan
  ASSERT_TRUE(app.set_rescan_settings(quick)) << app.error();
  runtime::RescanPolicy p;
  p.every = 1.5;
  p.reference = Vec3(1e-6, 1e-6, 0.0);
  // The prior on the velocity is an ambient AFM's (6 nm/min); this drift is ten times that.
  p.estimator.initial_velocity_sigma = 1e-8;
  ASSERT_TRUE(app.set_rescan_policy(p)) << app.error();
  h.frame(app);
  press(h, app, "Rescan");
  press(h, app, "Compensate drift");
  ASSERT_TRUE(app.rescan_policy().compensate_drift) << "the checkbox is on with the reference rescans";
  const runtime::SessionRescans& rescans = *app.session_rescans();
  // Frames until two measurements after the first feed-forward (the third).
  const auto t_now = [&] { return app.stack()->session().latest().t; };
  ASSERT_TRUE(eventually([&] { return rescans.drift().size() >= 5; }, [&] { h.frame(app); }));
  h.frame(app);
  const Vec3 v = rescans.drift().velocity();
  const Vec3 comp = rescans.rescanner().compensation_at(t_now());
  std::printf(
      "%zu measurements by %.1f s: drift %.3f %.3f %.3f nm/s (true 1 1 1); fed forward %.2f %.2f %.2f nm "
      "(true drift %.2f nm)\n",
      rescans.drift().size(), t_now(), 1e9 * v.x(), 1e9 * v.y(), 1e9 * v.z(), 1e9 * comp.x(), 1e9 * comp.y(),
      1e9 * comp.z(), 1e9 * rate.x() * t_now());
  EXPECT_EQ(rescans.failed_registrations(), 0u);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(v[a], rate[a], 0.2 * rate[a]) << a;
    // The session was sent the feed-forward: the drift since the start.
    EXPECT_NEAR(comp[a], rate[a] * t_now(), 0.2 * rate[a] * t_now()) << a;
  }
}

}  // namespace
}  // namespace telenano::gui
