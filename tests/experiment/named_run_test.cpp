#include "telenano/experiment/named_run.hpp"

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "temp_path.hpp"

namespace telenano::experiment {
namespace {

TEST(NamedRun, KnowsTheSevenExperimentsAndTheirDefaults) {
  const auto& names = experiment_names();
  ASSERT_EQ(names.size(), 7u);
  EXPECT_EQ(names.front(), "touch-z");
  EXPECT_EQ(default_config("push-rod").source, push_rod_config().source);
  EXPECT_EQ(default_config("drift").source, drift_config().source);
  EXPECT_EQ(default_config("push-particle").source, push_config().source);
  EXPECT_EQ(default_config("touch-z").source, paper_config().source);
}

TEST(NamedRun, RefusesAnUnknownName) {
  try {
    (void)run_named("touch-w", paper_config(), {});
    FAIL() << "no throw";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "NAME");
  }
}

// touch-z's summary: the command's keys, "out", and one line of text.
TEST(NamedRun, TouchZGivesTheCommandsSummary) {
  const std::filesystem::path out = test::temp_path("named_run");
  const NamedRun r = run_named("touch-z", paper_config(), out);
  for (const char* k : {"pull_off_N", "max_repulsive_N", "jump_in_separation_m", "jump_off_separation_m",
                        "predicted_jump_in_separation_m", "predicted_jump_off_separation_m", "hand_jitter_N",
                        "hand_peak_N", "free_rms_N", "out"})
    EXPECT_TRUE(r.summary.contains(k)) << k;
  EXPECT_EQ(r.summary["out"].get<std::string>(), out.string());
  EXPECT_LT(r.summary["pull_off_N"].get<double>(), -70e-9);
  EXPECT_EQ(r.text.rfind("touch-z: pull-off", 0), 0u) << r.text;
  EXPECT_EQ(std::count(r.text.begin(), r.text.end(), '\n'), 1);
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace telenano::experiment
