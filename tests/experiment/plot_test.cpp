#include "telenano/experiment/plot.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/viewer/image.hpp"
#include "temp_path.hpp"

namespace telenano::experiment {
namespace {

// A touch-like trace: the master's y (D) down 30 mm and back, Fz swinging
// between -80 and +100 nN.
std::vector<TraceRow> trace() {
  std::vector<TraceRow> rows(400);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double t = 1e-3 * static_cast<double>(i);
    rows[i].t = t;
    rows[i].p_DM.y() = -30e-3 * std::sin(kPi * t / 0.4);
    rows[i].f_T_S.z() = 10e-9 + 90e-9 * std::sin(2.0 * kPi * t / 0.4);
  }
  return rows;
}

// The paper's layout: the master motion in the top panel (y drawn blue), the
// tip force in the bottom one (z drawn green), at the size asked for.
TEST(Plot, DrawsTheMasterAboveAndTheForceBelowAtTheGivenSize) {
  const auto path = test::temp_path("force.png");
  plot_force_figure(trace(), {"a touch", {1}, {2}, 800, 600}, path);
  const viewer::RgbaImage im = viewer::read_png(path);
  std::filesystem::remove(path);
  ASSERT_EQ(im.width, 800);
  ASSERT_EQ(im.height, 600);
  auto is_blue = [](viewer::Rgb8 c) { return c.b > 150 && c.r < 90 && c.g < 110; };
  auto is_green = [](viewer::Rgb8 c) { return c.g > 100 && c.r < 80 && c.b < 110; };
  int blue_top = 0, blue_bottom = 0, green_top = 0, green_bottom = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const viewer::Rgb8 c = im.at(x, y);
      const bool top = y < im.height / 2;
      blue_top += top && is_blue(c);
      blue_bottom += !top && is_blue(c);
      green_top += top && is_green(c);
      green_bottom += !top && is_green(c);
    }
  EXPECT_GT(blue_top, 300) << "the master's y curve";
  EXPECT_GT(green_bottom, 300) << "the force's z curve";
  EXPECT_LT(blue_bottom, blue_top / 20);
  EXPECT_LT(green_top, green_bottom / 20);
}

TEST(Plot, RefusesATooShortTraceAndAnUnwritablePath) {
  std::vector<TraceRow> one(1);
  try {
    plot_force_figure(one, {"x", {1}, {2}}, test::temp_path("one.png"));
    FAIL() << "a one-row trace accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "trace");
  }
  EXPECT_THROW(plot_force_figure(trace(), {"x", {1}, {2}}, "/nonexistent-dir/force.png"), FileError);
}

}  // namespace
}  // namespace telenano::experiment
