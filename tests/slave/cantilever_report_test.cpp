#include "telenano/slave/cantilever_report.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/slave/force_sensor.hpp"

namespace telenano::slave {
namespace {

physics::CantileverParameters paper_beam() {
  physics::CantileverParameters p;
  p.length = 155e-6;
  p.width = 50e-6;
  p.thickness = 3e-6;
  p.tip_height = 3e-6;
  p.tilt = 15.0 * kPi / 180.0;
  p.poisson = 0.27;
  p.kz = 8.0;
  return p;
}

TEST(CantileverReport, HoldsTheBeamsFiguresAndItsLateralChannel) {
  const physics::Cantilever c(paper_beam());
  const nlohmann::json j = cantilever_report(c, kRoomTemperature);
  EXPECT_EQ(j["kz"].get<double>(), 8.0);
  EXPECT_EQ(j["kxz"].get<double>(), c.kxz());
  EXPECT_EQ(j["k_lateral_N_per_m"].get<double>(), c.k_phi());
  EXPECT_EQ(j["thermal_noise"].get<double>(), c.thermal_noise(kRoomTemperature));
  EXPECT_EQ(j["lateral_sensitivity_m_per_V"].get<double>(),
            lateral_sensitivity_from_normal(kPaperNormalSensitivity, c));
  // Without E and Sy no failure limits; without a density no resonance.
  EXPECT_FALSE(j.contains("fz_max"));
  EXPECT_FALSE(j.contains("dtheta_max"));
  EXPECT_FALSE(j.contains("resonance_frequency"));
}

TEST(CantileverReport, MaterialAddsTheLimitsAndTheResonance) {
  physics::CantileverParameters p = paper_beam();
  p.youngs_modulus = 169e9;
  p.yield_strength = 7e9;
  p.density = 2330.0;
  const physics::Cantilever c(p);
  const nlohmann::json j = cantilever_report(c, 300.0, 20e-9);
  EXPECT_EQ(j["fz_max"].get<double>(), *c.max_normal_force());
  EXPECT_EQ(j["dtheta_max"].get<double>(), *c.max_deflection());
  EXPECT_EQ(j["resonance_frequency"].get<double>(), *c.resonance_frequency());
}

TEST(CantileverReport, RefusesABadTemperatureOrSensitivity) {
  const physics::Cantilever c(paper_beam());
  EXPECT_THROW(cantilever_report(c, 0.0), InvalidParameter);
  EXPECT_THROW(cantilever_report(c, 300.0, -1.0), InvalidParameter);
}

}  // namespace
}  // namespace telenano::slave
