// The GUI's list of rescans across a rebuild of its own stack: the rescans
// of the old stack stay listed (marked as its), with their images; the new
// stack's picture starts from its own scan and objects, and its rescans are
// listed after them.
#include <cstdio>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "../viewer/gl_context.hpp"
#include "gui_harness.hpp"
#include "telenano/gui/gui_app.hpp"

namespace telenano::gui {
namespace {

// A small rescan: 16 px over 300 nm at 32 lines/s, half a second of loop time.
runtime::RescanSettings small_quick_rescans() {
  runtime::RescanSettings r;
  r.px = 16;
  r.line_rate = 32.0;
  return r;
}

// "Rescan around the tip" in the panel, then frames until `n` rescans are listed and the hold is over.
bool rescan_tip_until(test::GuiHarness& h, GuiApp& app, std::size_t n) {
  test::press(h, app, "Rescan around the tip");
  if (!app.error().empty()) return false;
  return test::eventually(
      [&] {
        const GuiRescans* r = app.rescans();
        return r != nullptr && app.rescan_list().size() == n && !r->busy();
      },
      [&] { h.frame(app); });
}

TEST(GuiRescanList, TheListAndItsImagesSurviveARebuildOfTheStackMarkedAsTheOldStacks) {
  TELENANO_REQUIRE_GL();
  test::GuiHarness h;
  GuiApp app(test::small_gui_settings());
  ASSERT_NE(app.rescans(), nullptr) << app.error();
  ASSERT_TRUE(app.set_rescan_settings(small_quick_rescans())) << app.error();
  EXPECT_EQ(app.newest_rescan_image(), nullptr) << "no rescan yet";
  EXPECT_FALSE(app.newest_rescan_window());
  h.frame(app);
  test::press(h, app, "Rescan");  // the header opens
  ASSERT_TRUE(rescan_tip_until(h, app, 1)) << app.error();
  const std::size_t first_stack = app.rescan_stack();
  const GuiRescanRecord r = app.rescan_list()[0];
  EXPECT_EQ(r.index, 1u);
  EXPECT_EQ(r.reason, "tip");
  EXPECT_TRUE(r.done()) << r.status;
  EXPECT_EQ(r.stack, first_stack);
  ASSERT_NE(r.height, nullptr);
  EXPECT_EQ(r.height->xres, 16u);
  // The list holds what the session imaged: the same heights, the same window.
  const runtime::Rescan& imaged = app.session_rescans()->rescanner().rescans()[0];
  EXPECT_EQ(r.height->data, imaged.height.data);
  EXPECT_EQ(r.window.x0, imaged.window.x0);
  EXPECT_EQ(app.newest_rescan_image(), r.height.get());
  ASSERT_TRUE(app.newest_rescan_window());
  EXPECT_EQ(app.newest_rescan_window()->width, r.window.width);
  const std::vector<float> heights(r.height->data.begin(), r.height->data.end());

  // Apply: a new stack over the same scan. The world starts over, and so
  // does the picture; the list keeps the old stack's rescan and image.
  ASSERT_TRUE(app.apply(app.settings())) << app.error();
  h.frame(app);
  ASSERT_EQ(app.rescan_list().size(), 1u);
  EXPECT_GT(app.rescan_stack(), first_stack);
  const GuiRescanRecord& kept = app.rescan_list()[0];
  EXPECT_EQ(kept.stack, first_stack);
  ASSERT_NE(kept.height, nullptr);
  EXPECT_EQ(std::vector<float>(kept.height->data.begin(), kept.height->data.end()), heights);
  const std::string line = rescan_line(kept, app.rescan_stack());
  std::printf("after the rebuild: \"%s\"\n", line.c_str());
  EXPECT_NE(line.find("rebuilt since"), std::string::npos) << line;
  EXPECT_EQ(app.newest_rescan_image(), nullptr) << "none on the running stack";
  EXPECT_EQ(app.session_rescans()->rescanner().rescans().size(), 0u) << "the new stack's own rescans";
  EXPECT_EQ(app.rescan_settings().px, 16u) << "the panel's settings went to the new stack";
  EXPECT_EQ(app.session_rescans()->rescanner().settings().px, 16u);

  // The new stack's first rescan is listed after the old one's.
  ASSERT_TRUE(rescan_tip_until(h, app, 2)) << app.error();
  const GuiRescanRecord& fresh = app.rescan_list()[1];
  EXPECT_EQ(fresh.index, 1u) << "numbered on its stack";
  EXPECT_EQ(fresh.stack, app.rescan_stack());
  EXPECT_EQ(app.newest_rescan_image(), fresh.height.get());
  EXPECT_EQ(rescan_line(fresh, app.rescan_stack()).find("rebuilt since"), std::string::npos);
  EXPECT_EQ(app.rescan_list()[0].stack, first_stack);
}

}  // namespace
}  // namespace telenano::gui
