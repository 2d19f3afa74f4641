#include "telenano/experiment/loop_times.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include "temp_path.hpp"

namespace telenano::experiment {

TEST(LoopTimes, TableHasEveryRowWithThePapersFigures) {
  ExperimentConfig c = paper_config();
  c.stack.surface = "synthetic:tips,xres=128,yres=128";
  LoopTimesParams p;
  p.haptic_seconds = 0.3;
  p.force_calls = 2000;
  bool timer_called = false;
  // A frame timer stands for the viewer's: its figures must land in the graphics row.
  p.graphics = [&](std::size_t frames) {
    timer_called = true;
    return std::vector<double>(frames, 0.02);
  };
  const auto dir = test::temp_path("lt");
  const LoopTimesResult r = run_loop_times(c, p, dir);
  EXPECT_TRUE(timer_called);
  ASSERT_EQ(r.rows.size(), 4u);
  EXPECT_EQ(r.rows[0].name, "haptic loop");
  EXPECT_EQ(r.rows[0].paper_s, 1e-3);
  // The period is the nominal 1 ms plus a non-negative error.
  EXPECT_GE(r.rows[0].p50_s, 1e-3);
  EXPECT_GE(r.rows[0].p99_s, r.rows[0].p50_s);
  EXPECT_EQ(r.rows[1].name, "haptic tick");
  EXPECT_GT(r.rows[1].p50_s, 0.0);
  EXPECT_EQ(r.rows[2].name, "graphics loop");
  EXPECT_EQ(r.rows[2].paper_s, 31.5e-3);
  EXPECT_EQ(r.rows[2].p50_s, 0.02);
  EXPECT_EQ(r.rows[3].name, "force calculation");
  EXPECT_EQ(r.rows[3].paper_s, 6e-6);
  EXPECT_GT(r.rows[3].p50_s, 0.0);
  std::ifstream md(dir / "table.md");
  std::stringstream ss;
  ss << md.rdbuf();
  for (const char* row : {"| haptic loop | 1.00 ms |", "| haptic tick |", "| graphics loop | 31.50 ms | 20.00 ms |",
                          "| force calculation | 6.00 us |"})
    EXPECT_NE(ss.str().find(row), std::string::npos) << row << "\n" << ss.str();
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace telenano::experiment
