#include "telenano/experiment/scripted_run.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/runtime/recorder_reader.hpp"
#include "temp_path.hpp"

namespace telenano::experiment {
namespace {

runtime::StackConfig small_stack() {
  runtime::StackConfig c;
  c.surface = "synthetic:tips,xres=64,yres=64";
  return c;
}

// Down 30 nm at the tip in 1 s, a hold, back up: it touches and comes off.
std::vector<master::Waypoint> touch_waypoints() {
  return {{0.0, Vec3::Zero()},
          {0.2, Vec3::Zero()},
          {1.2, Vec3(0.0, -30e-3, 0.0)},
          {1.5, Vec3(0.0, -30e-3, 0.0)},
          {2.5, Vec3::Zero()}};
}

TEST(ScriptedRun, TicksTheTrajectoryDeterministically) {
  const std::vector<TraceRow> a = run_scripted(small_stack(), touch_waypoints());
  const std::vector<TraceRow> b = run_scripted(small_stack(), touch_waypoints());
  ASSERT_EQ(a.size(), 2501u);  // 2.5 s at 1 kHz, both ends
  ASSERT_EQ(b.size(), a.size());
  bool touched = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].f_T_S, b[i].f_T_S) << i;
    touched = touched || a[i].contact;
  }
  EXPECT_TRUE(touched);
  EXPECT_FALSE(a.back().contact);
}

TEST(ScriptedRun, RecordsTheSessionAndTheTrace) {
  const std::filesystem::path out = test::temp_path("scripted_run");
  const std::vector<TraceRow> rows = run_scripted(small_stack(), touch_waypoints(), out);
  EXPECT_EQ(runtime::read_recording(out / "session.tnrec").samples.size(), rows.size());
  std::ifstream f(out / "trace.csv");
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header.rfind("t_s,master_x_m", 0), 0u) << header;
  std::filesystem::remove_all(out);
}

TEST(ScriptedRun, RefusesNoOrBadWaypoints) {
  EXPECT_THROW(run_scripted(small_stack(), {}), InvalidParameter);
  EXPECT_THROW(run_scripted(small_stack(), {{0.0, Vec3::Zero()}, {0.0, Vec3::Zero()}}), InvalidParameter);
}

}  // namespace
}  // namespace telenano::experiment
