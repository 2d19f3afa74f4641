// `telenano deform` and `telenano bench deform` through the real executable.
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace {

using telenano::test::run_cli;

// A 1 um, 256 px surface that is flat to 1 pm, so the deformed minimum is -d0.
const std::string kFlat = "synthetic:rough,rms=1e-12,xreal=1e-6,yreal=1e-6";

std::filesystem::path temp_file(const std::string& name) { return telenano::test::temp_path("deform-" + name); }

TEST(DeformCli, WritesADentThatGwyddionFormatsRead) {
  for (const std::string ext : {".gsf", ".gwy"}) {
    const auto out = temp_file("dent" + ext);
    const auto r = run_cli(TELENANO_EXE, {"deform", "--surface", kFlat, "--at", "5.01953125e-7,5.01953125e-7",
                                          "--depth", "2e-9", "--out", out.string(), "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto doc = nlohmann::json::parse(r.out);
    EXPECT_EQ(doc["model"], "hertz");
    EXPECT_NEAR(doc["contact_radius"].get<double>(), std::sqrt(30e-9 * 2e-9), 1e-15);
    EXPECT_NEAR(doc["z_at_contact"].get<double>(), doc["z_scan_at_contact"].get<double>() - 2e-9, 1e-18);
    const auto info = run_cli(TELENANO_EXE, {"info", out.string(), "--json"});
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const auto ch = nlohmann::json::parse(info.out)["channels"][0];
    // The contact is at a pixel centre: the lowest sample is the scan there - d0
    // (float32 in .gsf: 1e-7 relative).
    EXPECT_NEAR(ch["zmin"].get<double>(), -2e-9, 1e-11) << ext;
    EXPECT_LT(ch["zmax"].get<double>(), 1e-11) << ext;
    std::filesystem::remove(out);
  }
}

TEST(DeformCli, MaterialSetsTheSpread) {
  auto spread = [](const std::string& material) {
    const auto out = temp_file("m.gsf");
    const auto r = run_cli(TELENANO_EXE, {"deform", "--surface", kFlat, "--at", "5e-7,5e-7", "--load", "20e-9",
                                          "--material", material, "--out", out.string(), "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::filesystem::remove(out);
    const auto doc = nlohmann::json::parse(r.out);
    EXPECT_EQ(doc["model"], "maugis-dugdale");
    return doc["spread"].get<double>();
  };
  EXPECT_GT(spread("polystyrene"), 2.0 * spread("Si"));
}

TEST(DeformCli, BadInputExitsTwoNamingTheFlag) {
  const auto out = temp_file("bad.gsf").string();
  struct Case {
    std::vector<std::string> args;
    std::string flag;
  };
  const std::vector<Case> cases{
      {{"--at", "1e-7", "--depth", "1e-9", "--out", out}, "--at"},
      {{"--at", "1e-7,abc", "--depth", "1e-9", "--out", out}, "--at"},
      {{"--at", "2e-6,1e-7", "--depth", "1e-9", "--out", out}, "--at"},
      {{"--at", "1e-7,1e-7", "--depth", "-1e-9", "--out", out}, "--depth"},
      {{"--at", "1e-7,1e-7", "--depth", "1e-9", "--out", temp_file("bad.txt").string()}, "--out"},
      {{"--at", "1e-7,1e-7", "--depth", "1e-9", "--material", "cheese", "--out", out}, "--material"},
      {{"--at", "1e-7,1e-7", "--load", "1e-9", "--out", out}, "--load"},
      {{"--at", "1e-7,1e-7", "--depth", "1e-9", "--radius", "0", "--out", out}, "--radius"},
      {{"--at", "1e-7,1e-7", "--depth", "1e-9", "--youngs-modulus", "1e9", "--out", out}, "--poisson"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args{"deform", "--surface", kFlat};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = run_cli(TELENANO_EXE, args);
    EXPECT_EQ(r.exit_code, 2) << c.flag << ": " << r.err;
    EXPECT_NE(r.err.find(c.flag), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(DeformCli, ReportStatesItsBound) {
  const auto r = run_cli(TELENANO_EXE, {"deform", "--report", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_LE(doc["worst_rms_over_d0"].get<double>(), doc["bound"].get<double>());
  EXPECT_NEAR(doc["k"].get<double>(), doc["fitted_k"].get<double>(), 5e-4);
  EXPECT_EQ(doc["rows"].size(), 55u);  // every material of the table (11) at 5 loads
}

TEST(DeformCli, BenchPrintsExactlyTheIssueKeys) {
  const auto r = run_cli(TELENANO_EXE, {"bench", "deform", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc.size(), 4u);
  for (const char* key : {"update_us_200", "update_us_1024", "update_us_4096", "full_recompute_us_1024"}) {
    ASSERT_TRUE(doc.contains(key)) << key;
    EXPECT_GT(doc[key].get<double>(), 0.0) << key;
  }
}

}  // namespace
