// Driving a GuiApp without a window: one GUI frame into an offscreen target
// inside a headless ImGui frame on EGL, and a polling loop with a guard
// against a hang (not a timing check). Shared by the GUI's tests.
#pragma once

#include <chrono>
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

}  // namespace telenano::gui::test
