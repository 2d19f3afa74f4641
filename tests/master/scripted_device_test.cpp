#include "telenano/master/scripted_device.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "telenano/core/alloc_guard.hpp"
#include "telenano/core/error.hpp"
#include "temp_path.hpp"

namespace telenano::master {
namespace {

TEST(Trajectory, InterpolatesLinearlyWithSegmentVelocity) {
  const Trajectory t({{0.0, Vec3::Zero(), 1}, {2.0, Vec3(0.02, 0, 0), 3}});
  const TrajectoryPoint p = t.at(0.5);
  EXPECT_NEAR(p.p_DM.x(), 0.005, 1e-15);
  EXPECT_NEAR(p.v_DM.x(), 0.01, 1e-15);
  EXPECT_EQ(p.buttons, 1u);
  EXPECT_TRUE(t.at(2.5).finished);
  EXPECT_EQ(t.at(2.5).v_DM, Vec3::Zero());
  EXPECT_THROW(Trajectory({{0.0, Vec3::Zero(), 1}, {0.0, Vec3::Zero(), 1}}), InvalidParameter);
}

TEST(Trajectory, BuiltInProfiles) {
  const Trajectory ar = Trajectory::approach_retract(Vec3::Zero(), 5e-3, 1.0, 0.5, 1.0);
  EXPECT_NEAR(ar.at(1.2).p_DM.y(), -5e-3, 1e-15);  // down, holding
  EXPECT_NEAR(ar.at(2.5).p_DM.y(), 0.0, 1e-15);
  const Trajectory sweep = Trajectory::lateral_sweep(Vec3::Zero(), 0.04, 1.0, 2);
  EXPECT_NEAR(sweep.at(0.25).p_DM.x(), 0.02, 1e-15);
  EXPECT_NEAR(sweep.at(1.75).p_DM.x(), -0.02, 1e-15);
  EXPECT_DOUBLE_EQ(sweep.end_time(), 2.0);
  const Trajectory r = Trajectory::raster(Vec3::Zero(), 0.03, 0.02, 3, 1.0);
  EXPECT_NEAR(r.at(1.0).p_DM.x(), 0.03, 1e-15);  // end of line 0
  EXPECT_NEAR(r.at(1.1).p_DM.z(), 0.01, 1e-15);  // line 1 starts at the right
  EXPECT_NEAR(r.end_time(), 3.2, 1e-12);
  EXPECT_NEAR(r.at(3.2).p_DM.x(), 0.03, 1e-15);
}

TEST(Trajectory, ReadsCsvAndNamesTheBadLine) {
  const auto path = test::temp_path("traj.csv");
  {
    std::ofstream f(path);
    f << "# approach\nt,x,y,z,buttons\n0,0,0,0,1\n1,0,-0.005,0,1\n2,0,0,0,3\n";
  }
  const Trajectory t = Trajectory::from_csv(path);
  EXPECT_EQ(t.waypoints().size(), 3u);
  EXPECT_EQ(t.at(1.5).buttons, 1u);
  EXPECT_EQ(t.at(2.0).buttons, 3u);
  {
    std::ofstream f(path);
    f << "t,x,y,z\n0,0,0,0\n1,0,abc,0\n";
  }
  try {
    Trajectory::from_csv(path);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3, column 3"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(ScriptedDevice, FollowsItsTrajectoryWithoutAllocating) {
  ScriptedDevice d(Trajectory::lateral_sweep(Vec3::Zero(), 0.04, 1.0, 1));
  d.open();
  d.enable_forces();
  DeviceState s;
  AllocationGuard guard;
  DeviceStatus st = DeviceStatus::kOk;
  for (int i = 0; i < 250; ++i) {
    st = d.read(1e-3, s);
    d.write_force(Vec3(0, 1, 0));  // accepted, does not move a scripted operator
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_EQ(st, DeviceStatus::kOk);
  EXPECT_NEAR(s.p_DM.x(), 0.02, 1e-12);
  EXPECT_EQ(s.sequence, 250u);
  for (int i = 0; i < 800; ++i) st = d.read(1e-3, s);
  EXPECT_EQ(st, DeviceStatus::kFinished);
}

}  // namespace
}  // namespace telenano::master
