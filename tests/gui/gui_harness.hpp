// Driving a GuiApp without a window: one GUI frame into an offscreen target
// inside a headless ImGui frame on EGL, and a polling loop with a guard
// against a hang (not a timing check). Shared by the GUI's tests.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include "telenano/gui/gui_app.hpp"
#include "telenano/viewer/image.hpp"
#include "telenano/viewer/offscreen_target.hpp"
#include "telenano/viewer/overlay_context.hpp"

namespace telenano::gui::test {

constexpr int kGuiWidth = 1280, kGuiHeight = 800;  // [px]

// The GUI at a test's size: a 64 px Fig. 5 surface, no SCHED_FIFO spinning
// (the tests share the machine).
inline GuiSettings small_gui_settings() {
  GuiSettings s = default_gui_settings();
  s.stack.surface = "synthetic:tips,xres=64,yres=64";
  s.stack.session.realtime = false;
  return s;
}

// A push: a polished 2 x 2 um wafer (the view needs some relief), a gold
// sphere at (1, 1) um, the scripted tip 1 nm from its side, apex 8 nm up,
// pushed 30 nm along +x from 0.2 s to 0.5 s (alpha_p = 1e-6: 30 mm of master
// travel), then held there.
inline GuiSettings sphere_push_gui_settings() {
  GuiSettings s = small_gui_settings();
  s.stack.surface = "synthetic:rough,xres=128,yres=128,xreal=2e-6,yreal=2e-6,rms=0.15e-9";
  s.stack.objects.spheres.push_back({Vec3(1e-6, 1e-6, 0.0), 25e-9, "gold"});
  const double dz = 30e-9 + 8e-9 - 25e-9, dx = std::sqrt(56e-9 * 56e-9 - dz * dz);
  s.stack.start = runtime::StartPoint::kGiven;
  s.stack.start_xyz = Vec3(1e-6 - dx, 1e-6, 8e-9);
  s.stack.device = "scripted";
  const Vec3 along(30e-3, 0.0, 0.0);
  s.stack.waypoints = {{0.0, Vec3::Zero(), master::kButtonDeadman},
                       {0.2, Vec3::Zero(), master::kButtonDeadman},
                       {0.5, along, master::kButtonDeadman},
                       {60.0, along, master::kButtonDeadman}};
  return s;
}

struct GuiHarness {
  viewer::OffscreenTarget target{kGuiWidth, kGuiHeight, 0};
  viewer::OverlayContext imgui;
  // `in_frame`, when given, runs inside the ImGui frame before the GUI's.
  viewer::RgbaImage frame(GuiApp& app, const GuiInput& in = {}, const std::function<void()>& in_frame = {}) {
    target.bind();
    imgui.begin(kGuiWidth, kGuiHeight);
    if (in_frame) in_frame();
    app.frame(in, kGuiWidth, kGuiHeight, 1.0, 1.0 / 60.0);
    imgui.end();
    return target.read();
  }
};

// Presses the widget called `label` in the panel column: activated during
// one frame, it acts in the next, as after a click.
inline void press(GuiHarness& h, GuiApp& app, const char* label) {
  h.frame(app, {}, [label] {
    ImGuiWindow* column = ImGui::FindWindowByName("telenano");
    ASSERT_NE(column, nullptr) << "the panel column is drawn";
    ImGui::ActivateItem(column->GetID(label));
  });
  h.frame(app);
}

// How the renderer's heights compare with a picture's substrate over
// `scan` [m]: the largest difference between its texels and the substrate,
// and the largest the substrate differs from the scan by (what rescans changed).
struct PictureHeld {
  double worst = 0.0;
  double differs = 0.0;
};
inline PictureHeld picture_held(const GuiApp& app, const imaging::Picture& pic, const surface::HeightMap& scan) {
  const viewer::HeightPyramid& gpu = app.renderer().pyramid();
  PictureHeld out;
  for (std::size_t row = 0; row < scan.yres; ++row) {
    for (std::size_t col = 0; col < scan.xres; ++col) {
      const double held = gpu.data(0)[(scan.yres - 1 - row) * scan.xres + col];
      const auto want = static_cast<float>(pic.substrate().at(row, col) - app.renderer().frame().z_ref);
      out.worst = std::max(out.worst, std::abs(held - static_cast<double>(want)));
      out.differs = std::max(out.differs, std::abs(pic.substrate().at(row, col) - scan.at(row, col)));
    }
  }
  return out;
}

// Calls `step` until `done` holds or `guard` passes. The guard only stops a
// hang: a loaded machine under the sanitizers draws a frame in a second.
inline bool eventually(const std::function<bool()>& done, const std::function<void()>& step,
                       std::chrono::seconds guard = std::chrono::seconds(120)) {
  const auto until = std::chrono::steady_clock::now() + guard;
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    step();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

// Frames until the tip worker is idle (a guard against a hang, not a timing check).
inline bool tip_job_ends(GuiHarness& h, GuiApp& app) {
  return eventually([&] { return !app.tip_worker().busy(); }, [&] { h.frame(app); });
}

// Presses `button`, then draws frames until the job it started has ended;
// fails with the panel's error, or when no job started or it hangs.
inline ::testing::AssertionResult job_succeeds(GuiHarness& h, GuiApp& app, const char* button) {
  press(h, app, button);
  if (!app.error().empty()) return ::testing::AssertionFailure() << button << ": " << app.error();
  if (!app.tip_worker().busy()) return ::testing::AssertionFailure() << button << " started no job";
  if (!tip_job_ends(h, app)) return ::testing::AssertionFailure() << button << ": the job hangs";
  h.frame(app);
  if (!app.error().empty()) return ::testing::AssertionFailure() << button << ": " << app.error();
  return ::testing::AssertionSuccess();
}

}  // namespace telenano::gui::test
