#include "telenano/slave/cantilever_report.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "telenano/core/error.hpp"
#include "telenano/slave/force_sensor.hpp"

namespace telenano::slave {

nlohmann::json cantilever_report(const physics::Cantilever& c, double temperature, double normal_sensitivity) {
  if (!std::isfinite(temperature) || temperature <= 0.0)
    throw InvalidParameter("temperature", temperature, "must be > 0 [K]");
  if (!std::isfinite(normal_sensitivity) || normal_sensitivity <= 0.0)
    throw InvalidParameter("sensitivity", normal_sensitivity, "must be > 0 [m/V]");
  nlohmann::json j;
  j["kz"] = c.kz();
  j["S"] = c.S();
  j["kxz"] = c.kxz();
  j["k_phi"] = c.k_phi();
  j["ky"] = c.ky();
  j["kx"] = c.kx();
  j["dtheta_per_fx"] = c.dtheta_per_fx();
  j["dtheta_per_fz"] = c.dtheta_per_fz();
  j["torsion_design_ratio"] = c.torsion_design_ratio();
  j["thermal_noise"] = c.thermal_noise(temperature);
  // The lateral channel (docs/slave.md, "Lateral channel"): the tip-referred
  // torsional stiffness, the twist's share of d_y and the end-angle sensitivity.
  j["k_lateral_N_per_m"] = c.k_phi();
  j["torsion_fraction"] = c.torsion_fraction();
  j["lateral_sensitivity_m_per_V"] = lateral_sensitivity_from_normal(normal_sensitivity, c);
  const auto fz_max = c.max_normal_force();
  const auto dtheta_max = c.max_deflection();
  if (fz_max && dtheta_max) {
    j["fz_max"] = *fz_max;
    j["dtheta_max"] = *dtheta_max;
  }
  if (auto f0 = c.resonance_frequency()) j["resonance_frequency"] = *f0;
  return j;
}

}  // namespace telenano::slave
