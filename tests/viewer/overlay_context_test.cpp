// The headless ImGui context: what is drawn into its list between begin()
// and end() lands in the bound framebuffer, the context in use before is
// current again afterwards, and the frame holds imgui_mutex().
#include "telenano/viewer/overlay_context.hpp"

#include <future>

#include <gtest/gtest.h>
#include <imgui.h>

#include "gl.hpp"
#include "gl_context.hpp"
#include "telenano/viewer/offscreen_target.hpp"

namespace telenano::viewer {
namespace {

bool mutex_free_elsewhere() {
  return std::async(std::launch::async, [] {
           std::unique_lock<std::mutex> l(imgui_mutex(), std::try_to_lock);
           return l.owns_lock();
         }).get();
}

TEST(OverlayContext, DrawsItsListIntoTheBoundFramebuffer) {
  TELENANO_REQUIRE_GL();
  OffscreenTarget target(64, 48, 0);
  target.bind();
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGuiContext* before = ImGui::GetCurrentContext();
  OverlayContext overlay;
  EXPECT_EQ(ImGui::GetCurrentContext(), before) << "construction leaves the current context alone";
  ImDrawList& list = overlay.begin(64, 48);
  EXPECT_NE(ImGui::GetCurrentContext(), before);
  EXPECT_FALSE(mutex_free_elsewhere()) << "the frame holds imgui_mutex()";
  list.AddRectFilled({10.0f, 5.0f}, {30.0f, 20.0f}, IM_COL32(255, 0, 0, 255));
  overlay.end();
  EXPECT_EQ(ImGui::GetCurrentContext(), before);
  EXPECT_TRUE(mutex_free_elsewhere());
  const RgbaImage img = target.read();
  EXPECT_EQ(img.at(20, 10), (Rgb8{255, 0, 0})) << "list coordinates: top-left origin";
  EXPECT_EQ(img.at(40, 10), (Rgb8{0, 0, 255}));
  EXPECT_EQ(img.at(20, 30), (Rgb8{0, 0, 255}));
}

}  // namespace
}  // namespace telenano::viewer
