#include "telenano/runtime/teleop_stack.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/objects/scene_file.hpp"
#include "telenano/surface/sampling.hpp"

namespace telenano::runtime {
namespace {

StackConfig small() {
  StackConfig c;
  c.surface = "synthetic:tips,xres=128,yres=128";
  return c;
}

std::string name_of(const StackConfig& c) {
  try {
    TeleopStack s(c);
  } catch (const InvalidParameter& e) {
    return e.parameter();
  }
  return "accepted";
}

// Two approach-retract touches at the same place, no noise: the base height
// of the undeflected tip at each jump-in.
struct TwoTouches {
  double first_jump_in = 0.0, second_jump_in = 0.0;  // truth p_base z [m]
  double dent = 0.0;                                 // scan - deformed at the last contact point [m] (plastic only)
  std::vector<double> first_fz;                      // sensed Fz of every tick up to the retract's end [N]
};

TwoTouches touch_twice(bool plastic) {
  StackConfig c = small();
  c.start = StartPoint::kLowest;
  c.plastic_marks = plastic;
  for (auto& a : c.afm.stage.axes) {
    a.sensor_noise = 0.0;
    a.drift_rate = 0.0;
  }
  c.afm.sensor.electronic_noise = 0.0;
  c.afm.sensor.temperature = 0.0;
  const Vec3 down(0.0, -30e-3, 0.0);
  c.waypoints = {{0.0, Vec3::Zero(), master::kButtonDeadman}, {1.0, down, master::kButtonDeadman},
                 {1.2, down, master::kButtonDeadman},         {2.2, Vec3::Zero(), master::kButtonDeadman},
                 {3.2, down, master::kButtonDeadman},         {3.4, down, master::kButtonDeadman}};
  TeleopStack stack(c);
  TwoTouches r;
  bool was = false;
  int touches = 0;
  slave::TipIndentation last{};
  for (int i = 0; i < 3400; ++i) {
    stack.session().tick();
    const auto& snap = stack.session().latest();
    if (snap.indenting) last = snap.indentation;
    if (i < 2200) r.first_fz.push_back(snap.sensed.f_T_S.z());
    if (snap.sensed.in_contact && !was) {
      (touches == 0 ? r.first_jump_in : r.second_jump_in) = stack.afm().truth().p_base_S.z();
      ++touches;
    }
    was = snap.sensed.in_contact;
  }
  EXPECT_EQ(touches, 2);
  if (plastic) {
    const auto* d = stack.deformer();
    const auto how = surface::Interpolation::kBicubic;
    r.dent =
        surface::sample(d->scan(), last.x0, last.y0, how).z - surface::sample(d->deformed(), last.x0, last.y0, how).z;
  }
  return r;
}

}  // namespace

TEST(TeleopStack, ApproachRetractForSplitsTheRunAndSetsItsDuration) {
  StackConfig c = small();
  c.profile.name = "raster";
  approach_retract_for(c, 5.0);
  EXPECT_EQ(c.profile.name, "approach-retract");
  EXPECT_DOUBLE_EQ(c.profile.approach_time, 2.0);
  EXPECT_DOUBLE_EQ(c.profile.hold_time, 1.0);
  EXPECT_DOUBLE_EQ(c.profile.retract_time, 2.0);
  EXPECT_EQ(c.session.duration, 5.0);
}

TEST(TeleopStack, StartsAboveTheChosenPixel) {
  StackConfig c = small();
  TeleopStack high(c);
  const auto [zmin, zmax] = high.scan().z_range();
  EXPECT_EQ(high.start().z(), zmax);
  EXPECT_NEAR(high.afm().truth().p_base_S.z(), zmax + c.start_clearance, 1e-12);
  c.start = StartPoint::kLowest;
  TeleopStack low(c);
  EXPECT_EQ(low.start().z(), zmin);
  c.start = StartPoint::kGiven;
  c.start_xyz = Vec3(1e-6, 2e-6, 300e-9);
  TeleopStack given(c);
  EXPECT_NEAR(given.afm().truth().p_base_S.x(), 1e-6, 1e-12);
  EXPECT_NEAR(given.afm().truth().p_base_S.z(), 300e-9, 1e-12);
  // 100 substeps at 1 kHz keep the slave's substep at 10 us.
  EXPECT_EQ(high.afm().parameters().substeps, 100);
}

TEST(TeleopStack, RefusesBadChoicesNamingThem) {
  StackConfig c = small();
  c.device = "joystick";
  EXPECT_EQ(name_of(c), "device");
  c = small();
  c.profile.name = "circle";
  EXPECT_EQ(name_of(c), "profile");
  c = small();
  c.device = "replay";
  EXPECT_EQ(name_of(c), "replay_session");
  c = small();
  c.start_clearance = 0.0;
  EXPECT_EQ(name_of(c), "start_clearance");
  c = small();
  c.max_substep = 1e-3;
  EXPECT_EQ(name_of(c), "max_substep");
  c = small();
  c.position_scale = 1.0;
  EXPECT_EQ(name_of(c), "position_scale");
  c = small();
  c.channel = 5;
  EXPECT_EQ(name_of(c), "channel");
  EXPECT_EQ(name_of(small()), "accepted");
}

// Pressing past Fz_max (eq. 3; lowered here to 150 nN, above the ~80 nN of
// adhesion at jump-in) breaks the probe: the session's snapshot carries the
// warnings (past 80 % of it), then the latched fault; the controller, its
// slave no longer valid, holds the stage in its fault state however far the
// operator keeps pushing.
TEST(TeleopStack, APressPastFzMaxIsReportedByTheSessionAndTheStageIsHeld) {
  StackConfig c = small();
  c.afm.protection.max_force = 150e-9;
  c.profile.depth = 60e-3;  // 60 nm down at alpha_p = 1e-6: 40 nm past the surface, ~300 nN at kz = 8 N/m
  TeleopStack stack(c);
  Session& s = stack.session();
  int i = 0;
  for (; i < 2000 && s.latest().slave_status.fault == slave::SlaveFault::kNone; ++i) s.tick();
  ASSERT_EQ(s.latest().slave_status.fault, slave::SlaveFault::kProbeBroken) << "after " << i << " ticks";
  EXPECT_GT(s.latest().slave_status.warnings.force_warnings, 0u) << "the warning at 80 % of Fz_max comes first";
  EXPECT_NE(s.latest().slave_status.flags & slave::status_flags::kProbeBroken, 0u);
  EXPECT_GE(s.latest().slave_status.peak_force, 150e-9);
  EXPECT_LT(i, 2000) << "the scripted approach reaches 40 nm past the surface in 2 s";
  // The approach goes on for a while (to 2 s): the stage does not follow it down.
  const double z_fault = stack.afm().truth().p_base_S.z();
  double z_min = z_fault;
  for (int k = 0; k < 300; ++k) {
    s.tick();
    z_min = std::min(z_min, stack.afm().truth().p_base_S.z());
  }
  EXPECT_GT(z_min, z_fault - 0.5e-9) << "the broken probe went on down";
  EXPECT_EQ(s.latest().control_status, control::ControlStatus::kFault);
  EXPECT_NE(s.latest().out.flags & control::flags::kSlaveTimeout, 0u) << "the slave's reading is not valid";
  EXPECT_EQ(s.latest().out.f_DM, Vec3::Zero()) << "no force on the hand";
  EXPECT_EQ(s.latest().slave_status.fault, slave::SlaveFault::kProbeBroken) << "latched";
}

TEST(TeleopStack, PlasticMarksAreFeltOnTheNextTouch) {
  const TwoTouches elastic = touch_twice(false);
  const TwoTouches plastic = touch_twice(true);
  // Elastic recovery: the slave touches the scan both times; plastic: the
  // first touch left a dent the second one finds lower by its depth.
  EXPECT_NEAR(elastic.first_jump_in, plastic.first_jump_in, 1e-15);
  EXPECT_GT(plastic.dent, 0.1e-9);
  EXPECT_NEAR(elastic.second_jump_in - plastic.second_jump_in, plastic.dent, 0.03e-9);
  // During the first touch the slave never met the dent it was making (the
  // indentation already holds it): its force is the elastic run's, bit for bit.
  ASSERT_EQ(elastic.first_fz.size(), 2200u);
  std::size_t first_diff = 0;
  while (first_diff < 2200 && elastic.first_fz[first_diff] == plastic.first_fz[first_diff]) ++first_diff;
  EXPECT_EQ(first_diff, 2200u) << "tick " << first_diff << ": elastic "
                               << elastic.first_fz[std::min<std::size_t>(first_diff, 2199)] << " N, plastic "
                               << plastic.first_fz[std::min<std::size_t>(first_diff, 2199)] << " N";
  EXPECT_GT(*std::max_element(plastic.first_fz.begin(), plastic.first_fz.end()), 10e-9) << "pressed in";
}

}  // namespace telenano::runtime

namespace telenano::runtime {
namespace {

TEST(TeleopStack, ObjectsRestOnTheScanFromTheConfigurationOrAFile) {
  StackConfig c = small();
  const surface::HeightMap scan = load_stack_scan(c);
  const double x = scan.x_of_col(20), y = scan.y_of_row(30);
  c.objects.spheres.push_back({Vec3(x, y, 1.0), 25e-9, "gold"});  // z is the resting height, not this
  const objects::Scene s = load_stack_objects(c, scan);
  ASSERT_EQ(s.spheres.size(), 1u);
  // Resting: the sphere's bottom touches the surface, so it is no higher than the pixel below plus r.
  const double below = surface::sample(scan, x, y, surface::Interpolation::kBicubic).z;
  EXPECT_LE(s.spheres[0].centre_S.z(), below + 25e-9 + 1e-12);
  EXPECT_GE(s.spheres[0].centre_S.z(), below);
  TeleopStack stack(c);
  ASSERT_EQ(stack.objects().spheres.size(), 1u);
  EXPECT_DOUBLE_EQ(stack.objects().spheres[0].centre_S.z(), s.spheres[0].centre_S.z());

  // A scene file takes the place of the in-memory objects, and its errors name it.
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "telenano-stack-objects.toml";
  objects::Scene two = c.objects;
  two.spheres.push_back({Vec3(x + 10e-9, y, 0.0), 25e-9, "gold"});  // overlaps the first
  objects::write_scene(file, two);
  c.objects_file = file.string();
  try {
    TeleopStack refused(c);
    ADD_FAILURE() << "overlapping objects were accepted";
  } catch (const InvalidParameter& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("sphere 1 of 2"), std::string::npos) << what;
  }
  std::filesystem::remove(file);

  StackConfig off = small();
  off.objects.spheres.push_back({Vec3(-1e-6, 0.0, 0.0), 25e-9, "gold"});
  try {
    (void)load_stack_objects(off, scan);
    ADD_FAILURE() << "an object off the scan was accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("objects: sphere 1 of 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace telenano::runtime
