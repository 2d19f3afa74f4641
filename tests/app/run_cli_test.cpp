// `telenano run` and `telenano bench loop` through the real executable: the
// whole pipeline (scripted operator -> controller -> simulated AFM -> device)
// on the haptic thread, recorded and exported.
#include "run_cli.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

using telenano::test::run_cli;
using telenano::test::temp_path;

TEST(RunCli, ApproachRetractIsRecordedWithThePullOffOfTheSiliconPair) {
  const auto rec = temp_path("touch.tnrec");
  const auto r = run_cli(TELENANO_EXE,
                         {"run", "--surface", "synthetic:tips,xres=128,yres=128", "--record", rec.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // approach 2 s + hold 0.5 s + retract 2 s at 1 kHz, ended by the scripted device.
  EXPECT_EQ(j["ticks"].get<int>(), 4501);
  EXPECT_EQ(j["samples"].get<int>(), 4501);
  EXPECT_EQ(j["dropped_samples"].get<int>(), 0);
  EXPECT_GT(j["contact_ticks"].get<int>(), 1000);
  // 30 nm of tip travel from 20 nm above the apex: about 10 nm of push on the
  // 8 N/m cantilever (~80 nN plus the adhesion), and on retract the MD
  // pull-off of the paper's silicon pair, about -80 nN, sensed through the bridge.
  EXPECT_GT(j["max_repulsive_N"].get<double>(), 40e-9);
  EXPECT_LT(j["max_repulsive_N"].get<double>(), 200e-9);
  EXPECT_NEAR(j["max_attractive_N"].get<double>(), -80e-9, 12e-9);
  EXPECT_EQ(j["slave_fault"], "none");
  for (const char* k :
       {"device_read", "control", "slave_step", "force_calc", "device_write", "publish", "tick", "period_error"})
    EXPECT_TRUE(j["components_us"].contains(k)) << k;

  const auto csv = temp_path("touch.csv");
  const auto e = run_cli(TELENANO_EXE, {"export", rec.string(), "--csv", "--out", csv.string(), "--json"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(nlohmann::json::parse(e.out)["samples"].get<int>(), 4501);
  std::filesystem::remove(rec);
  std::filesystem::remove(csv);
  std::filesystem::remove(std::filesystem::path(csv).replace_extension(".events.csv"));
}

TEST(RunCli, BadOptionsAreRefusedNamingThem) {
  auto r = run_cli(TELENANO_EXE, {"run", "--device", "virtual"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--device"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"run", "--alpha-p", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("position_scale"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"run", "--rate", "nan"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli(TELENANO_EXE, {"run", "--device", "replay"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("replay_session"), std::string::npos) << r.err;
  r = run_cli(TELENANO_EXE, {"run", "--surface", "/nonexistent/scan.gwy"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/scan.gwy"), std::string::npos) << r.err;
}

TEST(BenchLoopCli, PrintsTheNamedKeys) {
  const auto r = run_cli(TELENANO_EXE, {"bench", "loop", "--rate", "1000", "--seconds", "0.3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rate_hz"].get<double>(), 1000.0);
  EXPECT_EQ(j["ticks"].get<int>(), 300);
  for (const char* k : {"p50", "p99", "max"}) EXPECT_TRUE(j["period_error_us"][k].is_number()) << k;
  for (const char* k : {"p50", "p99"}) EXPECT_TRUE(j["tick_us"][k].is_number()) << k;
  EXPECT_TRUE(j["missed"].is_number_integer());
  EXPECT_TRUE(j["baseline_sleep_only"]["period_error_us"]["p99"].is_number());
  EXPECT_LE(j["tick_us"]["p50"].get<double>(), j["tick_us"]["p99"].get<double>());
}

// The keys and nothing else; their values are timings (never asserted
// as limits here), so only that they are positive and finite.
TEST(BenchSlaveCli, PrintsTheNamedKeys) {
  const auto r = run_cli(TELENANO_EXE, {"bench", "slave", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.size(), 2u) << r.out;
  for (const char* k : {"step_ns", "step_ns_4096"}) {
    ASSERT_TRUE(j[k].is_number()) << k;
    EXPECT_GT(j[k].get<double>(), 0.0) << k;
    EXPECT_TRUE(std::isfinite(j[k].get<double>())) << k;
  }
}

}  // namespace

namespace {

TEST(RunCli, ObjectsFromASceneFileRestOnTheScanOrAreRefusedNamingTheFile) {
  const auto scene = temp_path("run-objects.toml");
  {
    std::ofstream f(scene);
    f << "[[sphere]]\nx = 2.0e-6\ny = 2.0e-6\nradius = 25e-9\nmaterial = \"gold\"\n";
  }
  auto r = run_cli(TELENANO_EXE, {"run", "--surface", "synthetic:tips,xres=64,yres=64", "--objects", scene.string(),
                                  "--profile", "hold", "--seconds", "0.05", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("objects").get<int>(), 1);
  {
    std::ofstream f(scene);
    f << "[[sphere]]\nx = 2.0e-6\ny = 2.0e-6\nradius = -25e-9\nmaterial = \"gold\"\n";
  }
  r = run_cli(TELENANO_EXE, {"run", "--surface", "synthetic:tips,xres=64,yres=64", "--objects", scene.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(scene.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sphere 1 of 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("radius"), std::string::npos) << r.err;
  std::filesystem::remove(scene);
}

}  // namespace
