// `telenano objects detect` and `telenano bench objects` through the real executable.
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "samples.hpp"

namespace {

using telenano::test::CliResult;
using telenano::test::run_cli;
using telenano::test::temp_path;

// 12 spheres of radius 20 nm on a flat, 256 x 256 px over 1 x 1 um, no tip, no noise.
const std::string kParticles = "synthetic:particles,xres=256,yres=256,count=12";

TEST(ObjectsCli, DetectJsonHasExactlyTheIssuesKeys) {
  const CliResult r = run_cli(TELENANO_EXE, {"objects", "detect", kParticles, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  std::set<std::string> top;
  for (const auto& [k, v] : doc.items()) top.insert(k);
  EXPECT_EQ(top, (std::set<std::string>{"count", "objects"}));
  ASSERT_EQ(doc["count"], 12);
  ASSERT_EQ(doc["objects"].size(), 12u);
  const std::set<std::string> keys = {"id", "type", "x", "y", "radius", "height", "base_z", "width"};
  int id = 1;
  for (const auto& o : doc["objects"]) {
    std::set<std::string> got;
    for (const auto& [k, v] : o.items()) got.insert(k);
    EXPECT_EQ(got, keys);
    EXPECT_EQ(o["id"], id++);
    EXPECT_EQ(o["type"], "sphere");
    EXPECT_NEAR(o["radius"].get<double>(), 20e-9, 0.02 * 20e-9);
    EXPECT_NEAR(o["height"].get<double>(), 2 * o["radius"].get<double>(), 1e-18);
    EXPECT_NEAR(o["base_z"].get<double>(), 0.0, 0.2e-9);
    // Without a tip the image of a sphere is as wide as the sphere (B.2, R = 0).
    EXPECT_NEAR(o["width"].get<double>(), 40e-9, 0.1 * 40e-9);
    EXPECT_GE(o["x"].get<double>(), 0.0);
    EXPECT_LE(o["x"].get<double>(), 1e-6);
    EXPECT_GE(o["y"].get<double>(), 0.0);
    EXPECT_LE(o["y"].get<double>(), 1e-6);
  }
}

TEST(ObjectsCli, DetectPrintsATableInNanometresAndASummary) {
  const CliResult r = run_cli(TELENANO_EXE, {"objects", "detect", kParticles});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("radius [nm]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("12 particle(s), radius "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" nm (median 20 nm)"), std::string::npos) << r.out;
}

TEST(ObjectsCli, TheWrittenSceneRestsOnTheWrittenSubstrate) {
  const auto scene = temp_path("detected.toml");
  const auto substrate = temp_path("substrate.gsf");
  const CliResult r = run_cli(TELENANO_EXE, {"objects", "detect", kParticles, "--out", scene.string(),
                                             "--substrate-out", substrate.string(), "--material", "latex"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("12 sphere(s) of latex"), std::string::npos) << r.out;
  ASSERT_TRUE(std::filesystem::exists(scene));
  ASSERT_TRUE(std::filesystem::exists(substrate));
  // The substrate holds no particle any more.
  const CliResult again =
      run_cli(TELENANO_EXE, {"objects", "detect", substrate.string(), "--json", "--min-height", "1e-9"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["count"], 0);
  // render loads the scene on the substrate (load_scene_on: validated, rested, no overlap).
  const auto png = temp_path("detected.png");
  const CliResult shot = run_cli(TELENANO_EXE, {"render", "--surface", substrate.string(), "--objects", scene.string(),
                                                "--view", "2d", "--size", "160x120", "--out", png.string(), "--json"});
  if (shot.exit_code == 2 && shot.err.find("EGL:") != std::string::npos) {
    if (telenano::test::running_in_ci()) {
      ADD_FAILURE() << shot.err;
    } else {
      std::cout << "[ SKIPPED  ] the render step: no headless OpenGL context: " << shot.err;
    }
  } else {
    ASSERT_EQ(shot.exit_code, 0) << shot.err;
    EXPECT_EQ(nlohmann::json::parse(shot.out)["objects"], 12);
  }
  for (const auto& p : {scene, substrate, png}) std::filesystem::remove(p);
}

TEST(ObjectsCli, BadInputExitsWith2AndSaysWhat) {
  const auto missing = temp_path("no-such-scan.gsf");
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"objects", "detect", missing.string()}, missing.string()},
      {{"objects", "detect", kParticles, "--channel", "5"}, "--channel"},
      {{"objects", "detect", kParticles, "--min-height", "0"}, "--min-height"},
      {{"objects", "detect", kParticles, "--min-height", "-1e-9"}, "--min-height"},
      {{"objects", "detect", kParticles, "--min-height", "nan"}, "--min-height"},
      {{"objects", "detect", kParticles, "--level", "cubic"}, "--level"},
      {{"objects", "detect", kParticles, "--out", temp_path("x.toml").string(), "--material", "mithril"}, "mithril"},
      {{"objects"}, "subcommand"},
  };
  for (const Case& c : cases) {
    const CliResult r = run_cli(TELENANO_EXE, c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args.back() << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  }
}

TEST(ObjectsCli, AChannelInDegreesIsRefused) {
  TELENANO_REQUIRE_SAMPLES(dir);
  const std::string file = (dir / "nanoafmr_kpg20080408.gwy").string();
  const CliResult r = run_cli(TELENANO_EXE, {"objects", "detect", file, "--channel", "1"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'deg'"), std::string::npos) << r.err;
  const CliResult ok = run_cli(TELENANO_EXE, {"objects", "detect", file, "--channel", "0", "--json"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(ObjectsCli, BenchPrintsTheDetectAndPushFiguresWithTheirBaselines) {
  const CliResult r = run_cli(TELENANO_EXE, {"bench", "objects", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  for (const char* key : {"detect_ms_4096", "level_ms_4096", "step_ns_0", "step_ns_100", "step_ns_10000",
                          "chain_push_us", "rod_push_us"}) {
    ASSERT_TRUE(doc.contains(key)) << key << " in " << r.out;
    EXPECT_GT(doc[key].get<double>(), 0.0) << key;  // a time, not a speed goal: those are the bench's
  }
}

}  // namespace
