// A small table of tip and sample materials with literature values (sources
// beside each entry in materials.cpp). Elastic values are isotropic
// approximations of materials that are partly anisotropic (Si, mica, HOPG):
// good to ~10-20 % for contact mechanics, not for device design.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "telenano/physics/contact_hertz_dmt_jkr.hpp"

namespace telenano::physics {

struct Material {
  std::string_view name;                 // short identifier ("Si", "Si3N4", ...)
  std::string_view description;          // what the values describe
  double youngs_modulus;                 // E [Pa]
  double poisson;                        // nu [-]
  double density;                        // rho [kg/m^3]
  double hamaker;                        // Hamaker constant across vacuum/air, same material both sides [J]
  std::optional<double> yield_strength;  // Sy [Pa] (brittle materials: fracture strength)
  // What objects made of it need (docs/objects.md):
  std::optional<double> friction;         // sliding friction on a substrate, nanoscale, ambient [-]
  std::optional<double> breaking_strain;  // tensile strain at fracture [-]
  std::optional<double> wall_thickness;   // a tube's wall [m]; none: a solid rod

  ElasticBody elastic() const noexcept { return {youngs_modulus, poisson}; }
};

// All entries, in a fixed order. Real-time safe (static storage).
std::span<const Material> materials() noexcept;
// Entry by name (case-sensitive); throws InvalidParameter("material") listing
// the known names when absent.
const Material& material(std::string_view name);

// Combining rule for the Hamaker constant of 1 and 2 across vacuum,
// A_12 ~ sqrt(A_11 A_22) [J] (Israelachvili, Intermolecular and Surface
// Forces, 3rd ed., eq. 13.16). Real-time safe.
double combined_hamaker(double a11, double a22) noexcept;

// Work of adhesion estimated from a Hamaker constant A [J] and the cut-off
// distance D0 = 0.165 nm: w = A / (12 pi D0^2) [J/m^2] (Israelachvili
// 3rd ed., Sec. 13.6: "universal" cut-off). Real-time safe.
double work_of_adhesion_from_hamaker(double hamaker) noexcept;

}  // namespace telenano::physics
