#include "telenano/experiment/touch.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "temp_path.hpp"

namespace telenano::experiment {
namespace {

// The paper's configuration in a reduced form: a 128 px Fig. 5 surface and a
// 1 s approach, 0.2 s hold, 1 s retract (the same tip travel, twice the speed).
ExperimentConfig reduced() {
  ExperimentConfig c = paper_config();
  c.stack.surface = "synthetic:tips,xres=128,yres=128";
  c.stack.profile.approach_time = 1.0;
  c.stack.profile.hold_time = 0.2;
  c.stack.profile.retract_time = 1.0;
  c.touch_xy.period = 2.0;
  return c;
}

std::filesystem::path out_dir(const char* name) {
  return test::temp_path(std::string("exp-") + name);
}

bool is_png(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  return f && std::string(sig + 1, 3) == "PNG" && std::filesystem::file_size(p) > 10000;
}

}  // namespace

TEST(TouchZ, ReproducesFig8WithThePredictedJumps) {
  const auto dir = out_dir("z");
  const TouchZResult r = run_touch_z(reduced(), dir);
  // Attraction before contact (the van der Waals tail) and repulsion in contact.
  EXPECT_LT(r.min_force_before_contact_N, -0.5e-9);
  EXPECT_GT(r.max_repulsive_N, 50e-9);
  // The operator feels the pull-off of the silicon pair: within 15 % of 80 nN.
  EXPECT_NEAR(r.pull_off_N, -80e-9, 0.15 * 80e-9);
  // Jumps where the cantilever line of 8 N/m leaves the force law: the
  // stage's closed-loop jitter (0.05 nm sensor noise) and the 30 pm of tip
  // travel per tick bound the agreement to about 0.15 nm.
  EXPECT_NEAR(r.predicted.compliance, 1.0 / 8.0, 0.02);
  EXPECT_NEAR(r.jump_in_separation_m, r.predicted.jump_in_separation, 0.15e-9);
  EXPECT_NEAR(r.jump_off_separation_m, r.predicted.jump_off_separation, 0.15e-9);
  // Jump-off about |pull-off| / kz above the surface: the deflection the cantilever adds.
  EXPECT_NEAR(r.predicted.jump_off_separation, 80e-9 / 8.0, 1.5e-9);
  EXPECT_GT(r.contact_ticks, 500u);

  // The outputs: trace.csv with one row per tick, summary.json with the named keys, force.png.
  std::ifstream csv(dir / "trace.csv");
  std::string line;
  std::size_t lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, r.trace.size() + 1);
  const auto j = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  for (const char* k : {"pull_off_N", "max_repulsive_N", "jump_in_separation_m", "jump_off_separation_m"})
    EXPECT_TRUE(j[k].is_number()) << k;
  EXPECT_EQ(j["pull_off_N"].get<double>(), r.pull_off_N);
  EXPECT_TRUE(is_png(dir / "force.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "session.tnrec"));
  std::filesystem::remove_all(dir);
}

TEST(TouchXy, PushingIntoAFlankGivesALateralForceAgainstTheMotion) {
  const auto dir = out_dir("xy");
  const TouchXyResult r = run_touch_xy(reduced(), dir);
  EXPECT_GT(r.contact_ticks, 100u);
  // Moving +x into the flank of a cone facing -x: the force pushes back (-x)
  // and, the flank leaning back at 25 deg from vertical, up (+z).
  EXPECT_LT(r.fx_min_N, -50e-9);
  EXPECT_GT(r.fz_max_N, 20e-9);
  // Attraction on leaving the flank: a +x pull (the adhesion) before the jump-off.
  EXPECT_GT(r.fx_max_N, 5e-9);
  EXPECT_TRUE(is_png(dir / "force.png"));
  std::filesystem::remove_all(dir);
}

}  // namespace telenano::experiment
