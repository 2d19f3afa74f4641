// `telenano convert` through the real executable: the written files read back.
#include <filesystem>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "run_cli.hpp"
#include "samples.hpp"

namespace telenano {
namespace {

std::filesystem::path tmp(const char* name) { return test::temp_path(name); }

TEST(ConvertCli, NanoscopeToGwyAndGsf) {
  TELENANO_REQUIRE_SAMPLES(dir);
  const auto in = (dir / "nanoafmr_kpg20080408.007").string();
  const auto gwy = tmp("_conv.gwy"), gsf = tmp("_conv.gsf");
  EXPECT_EQ(test::run_cli(TELENANO_EXE, {"convert", in, gwy.string()}).exit_code, 0);
  const auto r = test::run_cli(TELENANO_EXE, {"convert", in, gsf.string(), "--channel", "1"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto jg = nlohmann::json::parse(test::run_cli(TELENANO_EXE, {"info", gwy.string(), "--json"}).out);
  EXPECT_EQ(jg["channels"].size(), 2u);
  EXPECT_NEAR(jg["channels"][0]["zmax"].get<double>(), 1.04666e-08, 5e-14);
  const auto js = nlohmann::json::parse(test::run_cli(TELENANO_EXE, {"info", gsf.string(), "--json"}).out);
  EXPECT_EQ(js["channels"][0]["title"], "Phase");
  EXPECT_EQ(js["channels"][0]["z_unit"], "deg");
  EXPECT_NEAR(js["channels"][0]["zmax"].get<double>(), 33.13, 33.13 * 5e-6);
  std::filesystem::remove(gwy);
  std::filesystem::remove(gsf);
}

TEST(ConvertCli, LevelPlaneAndSynthetic) {
  const auto out = tmp("_tips.gsf");
  EXPECT_EQ(test::run_cli(TELENANO_EXE, {"convert", "synthetic:steps", out.string(), "--level", "plane"}).exit_code, 0);
  const auto j = nlohmann::json::parse(test::run_cli(TELENANO_EXE, {"info", out.string(), "--json"}).out);
  // A staircase levelled by its plane keeps about one step of range.
  EXPECT_LT(j["channels"][0]["zmax"].get<double>() - j["channels"][0]["zmin"].get<double>(), 1.0e-9);
  std::filesystem::remove(out);
}

TEST(ConvertCli, BadInputExitsTwoNamingTheFile) {
  TELENANO_REQUIRE_SAMPLES(dir);
  const auto bad = (dir / "pyspm_bruker_data_header.002").string();
  const auto r = test::run_cli(TELENANO_EXE, {"convert", bad, tmp("_x.gwy").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
  const auto ext = test::run_cli(TELENANO_EXE, {"convert", "synthetic:tips", tmp("_x.tiff").string()});
  EXPECT_EQ(ext.exit_code, 2);
  EXPECT_NE(ext.err.find(".gwy or .gsf"), std::string::npos) << ext.err;
  const auto lvl = test::run_cli(TELENANO_EXE, {"convert", "synthetic:tips", tmp("_x.gwy").string(), "--level", "x"});
  EXPECT_EQ(lvl.exit_code, 2);
}

}  // namespace
}  // namespace telenano
