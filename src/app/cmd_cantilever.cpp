// `telenano cantilever ...`: the paper's cantilever mechanics (eqs. 1-4) for
// a rectangular beam, SI in and out.
#include <cmath>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "command.hpp"
#include "flag_names.hpp"
#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/physics/cantilever.hpp"
#include "telenano/slave/cantilever_report.hpp"

namespace telenano::app {
namespace {

struct CantileverOptions {
  double length = 0, width = 0, thickness = 0, tip_height = 0, tilt_deg = 0, poisson = 0.27;
  std::optional<double> kz, youngs, yield, density;
  double temperature = kRoomTemperature;
  double sensitivity = slave::kPaperNormalSensitivity;  // normal bridge sensitivity [m/V]
  bool json = false;
};

// CLI flag names for the library's parameter names, so that errors name
// what the user typed.
constexpr FlagName kFlags[] = {{"length", "--length"},
                               {"width", "--width"},
                               {"thickness", "--thickness"},
                               {"tip_height", "--tip-height"},
                               {"tilt", "--tilt-deg"},
                               {"poisson", "--poisson"},
                               {"kz", "--kz"},
                               {"youngs_modulus", "--youngs-modulus"},
                               {"yield_strength", "--yield-strength"},
                               {"density", "--density"}};

void run(const CantileverOptions& o) {
  physics::CantileverParameters p;
  p.length = o.length;
  p.width = o.width;
  p.thickness = o.thickness;
  p.tip_height = o.tip_height;
  p.tilt = o.tilt_deg * kPi / 180.0;
  p.poisson = o.poisson;
  p.kz = o.kz;
  p.youngs_modulus = o.youngs;
  p.yield_strength = o.yield;
  p.density = o.density;
  if (!std::isfinite(o.temperature) || o.temperature <= 0.0)
    throw InvalidParameter("--temperature", o.temperature, "must be > 0");
  std::optional<physics::Cantilever> c;
  try {
    with_flag_names(kFlags, [&] { c.emplace(p); });
  } catch (const InvalidParameter& e) {
    // The library checks the tilt in radians; the flag gives degrees.
    if (e.parameter() == "--tilt-deg") throw InvalidParameter("--tilt-deg", o.tilt_deg, "must lie in [0, 90) deg");
    throw;
  }
  // The sensitivity's check names the flag; the temperature's is above.
  if (!std::isfinite(o.sensitivity) || o.sensitivity <= 0.0)
    throw InvalidParameter("--sensitivity", o.sensitivity, "must be > 0");
  const nlohmann::json j = slave::cantilever_report(*c, o.temperature, o.sensitivity);
  if (o.json) {
    print_json(j);
    return;
  }
  std::cout << fmt::format(
      "cantilever l = {:g} m, w = {:g} m, t = {:g} m, H = {:g} m, tilt = {:g} deg, nu = {:g}\n"
      "  kz    = {:.6g} N/m\n  S     = {:.6g}\n  kxz   = {:.6g} N/m\n  k_phi = {:.6g} N/m\n"
      "  ky    = {:.6g} N/m\n  kx    = {:.6g} N/m\n"
      "  d_theta = {:.6g} m/N * Fx + {:.6g} m/N * Fz\n"
      "  wH/(lt) = {:.4g} (torsion-only lateral sensing wants >> 1)\n"
      "  thermal noise = {:.4g} m rms at {:g} K\n"
      "  lateral: twist share of d_y = {:.4g}, sensitivity = {:.6g} m/V of H phi\n",
      o.length, o.width, o.thickness, o.tip_height, o.tilt_deg, o.poisson, c->kz(), c->S(), c->kxz(), c->k_phi(),
      c->ky(), c->kx(), c->dtheta_per_fx(), c->dtheta_per_fz(), c->torsion_design_ratio(),
      c->thermal_noise(o.temperature), o.temperature, c->torsion_fraction(),
      j["lateral_sensitivity_m_per_V"].get<double>());
  if (j.contains("fz_max"))
    std::cout << fmt::format("  Fz_max = {:.4g} N, d_theta_max = {:.4g} m (yield)\n", j["fz_max"].get<double>(),
                             j["dtheta_max"].get<double>());
  if (j.contains("resonance_frequency"))
    std::cout << fmt::format("  f0 = {:.6g} Hz\n", j["resonance_frequency"].get<double>());
}

const RegisterCommand kCantilever("cantilever", [](CLI::App& parent) {
  auto o = std::make_shared<CantileverOptions>();
  auto* cmd = parent.add_subcommand("cantilever", "Rectangular cantilever mechanics (paper eqs. 1-4), SI units");
  cmd->add_option("--length", o->length, "Beam length l [m]")->required();
  cmd->add_option("--width", o->width, "Beam width w [m]")->required();
  cmd->add_option("--thickness", o->thickness, "Beam thickness t [m]")->required();
  cmd->add_option("--tip-height", o->tip_height, "Tip height H [m]")->required();
  cmd->add_option("--tilt-deg", o->tilt_deg, "Tilt angle theta from the sample plane [deg]")->capture_default_str();
  cmd->add_option("--poisson", o->poisson, "Poisson ratio nu (torsion) [-]")->capture_default_str();
  cmd->add_option("--kz", o->kz, "Normal stiffness [N/m] (default: eq. 1 from --youngs-modulus)");
  cmd->add_option("--youngs-modulus", o->youngs, "Young's modulus E [Pa]");
  cmd->add_option("--yield-strength", o->yield, "Yield strength Sy [Pa] (with E: failure limits)");
  cmd->add_option("--density", o->density, "Density [kg/m^3] (with E: resonance frequency)");
  cmd->add_option("--temperature", o->temperature, "Temperature for thermal noise [K]")->capture_default_str();
  cmd->add_option("--sensitivity", o->sensitivity, "Normal bridge sensitivity [m/V] (for the lateral one)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print a JSON object (SI values)");
  cmd->callback([o] { run(*o); });
});

}  // namespace
}  // namespace telenano::app
