#include "telenano/experiment/touch.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

std::filesystem::path out_dir(const char* name) { return test::temp_path(std::string("exp-") + name); }

bool is_png(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  return f && std::string(sig + 1, 3) == "PNG" && std::filesystem::file_size(p) > 10000;
}

// The hand force (hand_fx_N .. hand_fz_N) and the contact flag of each row of trace.csv.
struct CsvHand {
  std::vector<std::array<double, 3>> f;
  std::vector<int> contact;
};

CsvHand read_csv_hand(const std::filesystem::path& csv_path) {
  std::ifstream csv(csv_path);
  std::string line;
  std::getline(csv, line);  // the header: hand_fx_N is column 11, contact column 16
  CsvHand h;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    h.f.push_back({v.at(11), v.at(12), v.at(13)});
    h.contact.push_back(static_cast<int>(v.at(16)));
  }
  return h;
}

// The summary's hand keys against the same figures recomputed here from trace.csv.
void expect_hand_keys_match_the_trace(const std::filesystem::path& dir) {
  const CsvHand h = read_csv_hand(dir / "trace.csv");
  ASSERT_GT(h.f.size(), 2u);
  double step2 = 0.0, peak = 0.0, free2 = 0.0;
  std::size_t free_n = 0;
  bool touched = false;
  for (std::size_t k = 0; k < h.f.size(); ++k) {
    const double n2 = h.f[k][0] * h.f[k][0] + h.f[k][1] * h.f[k][1] + h.f[k][2] * h.f[k][2];
    peak = std::max(peak, std::sqrt(n2));
    if (k > 0)
      for (std::size_t i = 0; i < 3; ++i) step2 += (h.f[k][i] - h.f[k - 1][i]) * (h.f[k][i] - h.f[k - 1][i]);
    touched = touched || h.contact[k] != 0;
    if (!touched) {
      free2 += n2;
      ++free_n;
    }
  }
  const double jitter = std::sqrt(step2 / static_cast<double>(h.f.size() - 1));
  const double free_rms = free_n > 0 ? std::sqrt(free2 / static_cast<double>(free_n)) : 0.0;
  const auto j = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  for (const char* k : {"hand_jitter_N", "hand_peak_N", "hand_jitter_fraction", "free_rms_N", "free_ticks"})
    ASSERT_TRUE(j.contains(k) && j[k].is_number()) << k;
  EXPECT_GT(j["hand_jitter_N"].get<double>(), 0.0);
  EXPECT_GE(j["free_rms_N"].get<double>(), 0.0);
  EXPECT_NEAR(j["hand_jitter_N"].get<double>(), jitter, 1e-9 * jitter);
  EXPECT_NEAR(j["hand_peak_N"].get<double>(), peak, 1e-12 * peak);
  EXPECT_NEAR(j["hand_jitter_fraction"].get<double>(), jitter / peak, 1e-9 * jitter / peak);
  EXPECT_NEAR(j["free_rms_N"].get<double>(), free_rms, 1e-9 * free_rms + 1e-300);
  EXPECT_EQ(j["free_ticks"].get<std::size_t>(), free_n);
}

// The sensed force on the flank, low-passed below 50 Hz, is the quasi-static
// equilibrium of the beam, the tip's sphere on the flank and the sliding
// friction (flank_prediction.hpp) within 10 %, where the base has gone 90 %
// of its way out; the summary holds both.
TEST(TouchXy, TheFlankForceIsTheQuasiStaticPrediction) {
  const auto dir = out_dir("xy-predicted");
  const TouchXyResult r = run_touch_xy(reduced(), dir);
  ASSERT_TRUE(r.predicted.found);
  std::printf("flank: predicted %.1f nN, measured (< 50 Hz) %.1f nN, true %.1f nN\n", 1e9 * r.predicted.sensed_S.norm(),
              1e9 * r.measured_low_pass.norm(), 1e9 * r.predicted.force_S.norm());
  EXPECT_GT(r.predicted.sensed_S.norm(), 100e-9);
  EXPECT_LT(r.predicted_relative_error, 0.10);
  // The sensor splits the deflection along the normal: the friction it
  // does not see makes the sensed force smaller than the true one.
  EXPECT_LT(r.predicted.sensed_S.norm(), r.predicted.force_S.norm());
  std::ifstream in(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_NEAR(j.at("predicted").at("flank_force_magnitude_N").get<double>(), r.predicted.sensed_S.norm(), 1e-15);
  EXPECT_NEAR(j.at("predicted").at("relative_error").get<double>(), r.predicted_relative_error, 1e-12);
  std::filesystem::remove_all(dir);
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
  EXPECT_EQ(j["fed_pull_off_N"].get<double>(), r.fed_pull_off_N);
  EXPECT_EQ(j["force_filter"].get<std::string>(), "kalman");
  // The hand's keys beside the old ones; the peak is the largest hand force the summary already had.
  expect_hand_keys_match_the_trace(dir);
  EXPECT_EQ(j["hand_peak_N"].get<double>(), j["max_hand_force_N"].get<double>());
  // The tip starts 20 nm above the surface: free ticks before the jump-in.
  EXPECT_GT(r.hand.free_ticks, 100u);
  EXPECT_TRUE(is_png(dir / "force.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "session.tnrec"));
  std::filesystem::remove_all(dir);
}

// The force filter on and off on the same run: the hand's tick-to-tick
// jitter drops with it, and the pull-off, sensed and fed back, stays the
// predicted one within 2 %: the jump-off reaches the hand as the step it is.
TEST(TouchZ, TheForceFilterCutsTheHandsJitterAndKeepsThePullOff) {
  ExperimentConfig on = reduced();
  ASSERT_EQ(on.stack.force_filter, control::ForceFilter::kKalman);
  ExperimentConfig off = on;
  off.stack.force_filter = control::ForceFilter::kOff;
  const TouchZResult a = run_touch_z(on, {});
  const TouchZResult b = run_touch_z(off, {});
  std::printf(
      "hand jitter: filter on %.4g N, off %.4g N; free RMS on %.4g N, off %.4g N; pull-off sensed %.4g N, "
      "fed on %.4g N, off %.4g N, predicted %.4g N\n",
      a.hand.jitter_N, b.hand.jitter_N, a.hand.free_rms_N, b.hand.free_rms_N, a.pull_off_N, a.fed_pull_off_N,
      b.fed_pull_off_N, a.predicted.pull_off_force);
  EXPECT_LT(a.hand.jitter_N, 0.9 * b.hand.jitter_N);
  // The goal: 3 % of the peak. What is left is the lateral channel's noise
  // through the filter; the stage's jitter above the reading's band is
  // averaged out in the tick's mean (docs/slave.md).
  EXPECT_LT(a.hand.jitter_N, 0.03 * a.hand.peak_N);
  // Before contact the hand feels only the sensor's noise, almost all of it the
  // lateral channel's: out of contact the filter passes sqrt(0.101) of that
  // (docs/control.md, "Out of contact"), within the 0.01 N the hand may feel.
  EXPECT_LT(a.hand.free_rms_N, 0.45 * b.hand.free_rms_N);
  EXPECT_LT(a.hand.free_rms_N, 0.01);
  const double predicted = a.predicted.pull_off_force;
  for (double pull : {a.pull_off_N, a.fed_pull_off_N, b.pull_off_N, b.fed_pull_off_N})
    EXPECT_NEAR(pull, predicted, 0.02 * std::abs(predicted));
  // Off, the force fed back is the sensed one.
  EXPECT_EQ(b.fed_pull_off_N, b.pull_off_N);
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
  // The hand's tick-to-tick jitter within 3 % of its peak.
  EXPECT_LT(r.hand.jitter_N, 0.03 * r.hand.peak_N);
  expect_hand_keys_match_the_trace(dir);
  EXPECT_GT(r.hand.peak_N, 0.0);
  EXPECT_TRUE(is_png(dir / "force.png"));
  std::filesystem::remove_all(dir);
}

}  // namespace telenano::experiment
