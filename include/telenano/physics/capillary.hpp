// Capillary force of a water meniscus between a sphere and a flat in humid
// air: Laplace pressure over the wetted area plus the surface-tension ring
// force, with the meniscus in equilibrium with the vapour (Kelvin radius).
#pragma once

namespace telenano::physics {

struct CapillaryParameters {
  double radius = 0.0;             // sphere radius R [m]
  double relative_humidity = 0.5;  // p/p_sat [-], in (0, 1)
  double contact_angle = 0.0;      // water contact angle theta [rad], same on both surfaces, [0, pi/2)
  double surface_tension = 0.072;  // gamma [N/m] (water, 25 C)
  double molar_volume = 18.07e-6;  // V_m [m^3/mol] (water, 25 C)
  double temperature = 298.15;     // T [K]
};

// Sphere-plane meniscus (Butt & Kappl 2009, "Normal capillary forces", Adv.
// Colloid Interface Sci. 146: the small-meniscus, R >> r_K approximations):
//   Kelvin radius r_K = gamma V_m / (R_gas T ln(RH)) < 0 (meniscus curvature),
//   meniscus exists for gap D < D_max = 2 |r_K| cos(theta),
//   wetted radius x^2 = 2 R (D_max - D) (sphere profile),
//   F_Laplace = -pi x^2 gamma / |r_K|  (= -4 pi R gamma cos(theta) at D = 0),
//   F_tension = -2 pi x gamma sin(theta + x/R) (vertical component at the
//   contact line on the sphere; small when R >> r_K).
// Forces < 0 attract. Constructor throws InvalidParameter ("radius",
// "relative_humidity", "contact_angle", "surface_tension", "molar_volume",
// "temperature").
class CapillarySpherePlane {
 public:
  explicit CapillarySpherePlane(const CapillaryParameters& params);
  double kelvin_radius() const noexcept { return kelvin_radius_; }  // r_K [m], < 0
  double max_gap() const noexcept { return max_gap_; }              // D_max [m]
  // Force [N] at gap D [m]; gaps <= 0 (contact) give the D = 0 force; D >=
  // D_max and NaN give 0 (no meniscus). Real-time safe.
  double force(double gap) const noexcept;

 private:
  CapillaryParameters p_;
  double kelvin_radius_;
  double max_gap_;
};

}  // namespace telenano::physics
