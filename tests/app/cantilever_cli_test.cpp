// `telenano cantilever`: the paper's worked example through the real executable.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace {

using telenano::test::run_cli;

const std::vector<std::string> kExample = {"cantilever", "--length",     "155e-6", "--width", "50e-6", "--thickness",
                                           "3e-6",       "--tip-height", "3e-6",   "--kz",    "8",     "--tilt-deg",
                                           "15",         "--poisson",    "0.27",   "--json"};

TEST(CantileverCli, PaperExampleJson) {
  const auto r = run_cli(TELENANO_EXE, kExample);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["kz"].get<double>(), 8.0);
  EXPECT_NEAR(j["kxz"].get<double>(), 275.5556, 1e-4);    // paper: 276
  EXPECT_NEAR(j["ky"].get<double>(), 2222.2222, 1e-4);    // paper: 2222
  EXPECT_NEAR(j["k_phi"].get<double>(), 11210.27, 0.01);  // paper: 11225 (nu 0.2683)
  EXPECT_NEAR(j["kx"].get<double>(), 7118.5185, 1e-4);
  EXPECT_NEAR(j["dtheta_per_fx"].get<double>(), 0.0358578, 1e-7);   // paper: 0.036
  EXPECT_NEAR(j["dtheta_per_fz"].get<double>(), -0.1198015, 1e-7);  // paper: -0.12
  EXPECT_FALSE(j.contains("fz_max"));
  // Lateral channel: k_phi, ky / (k_phi + ky), 34.4 nm/V * 3 H / (2 l) (docs/slave.md).
  EXPECT_NEAR(j["k_lateral_N_per_m"].get<double>(), 11210.26538349373, 1e-5);
  EXPECT_NEAR(j["torsion_fraction"].get<double>(), 0.16543638732088584, 1e-12);
  EXPECT_NEAR(j["lateral_sensitivity_m_per_V"].get<double>(), 9.987096774193549e-10, 1e-18);
}

TEST(CantileverCli, FailureLimitsWithModulusAndYield) {
  auto args = kExample;
  args.insert(args.end(), {"--youngs-modulus", "169e9", "--yield-strength", "7e9"});
  const auto r = run_cli(TELENANO_EXE, args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["fz_max"].get<double>(), 50e-6 * 9e-12 * 7e9 / (6.0 * 155e-6), 1e-12);
  EXPECT_NEAR(j["dtheta_max"].get<double>(), 2.0 * 155e-6 * 155e-6 * 7e9 / (3.0 * 169e9 * 3e-6), 1e-15);
}

TEST(CantileverCli, BadInputExitsTwoNamingTheFlag) {
  auto args = kExample;
  args[14] = "0.6";  // --poisson
  auto r = run_cli(TELENANO_EXE, args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--poisson"), std::string::npos) << r.err;
  args = kExample;
  args[2] = "-155e-6";  // --length
  r = run_cli(TELENANO_EXE, args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--length"), std::string::npos) << r.err;
  args = kExample;
  args[10] = "nan";  // --kz
  r = run_cli(TELENANO_EXE, args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--kz"), std::string::npos) << r.err;
}

}  // namespace
