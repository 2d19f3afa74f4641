// Electrostatic force between a conducting sphere and a conducting flat at a
// potential difference (bias minus contact potential).
#pragma once

namespace telenano::physics {

struct ElectrostaticParameters {
  double radius = 0.0;                 // sphere radius R [m]
  double voltage = 0.0;                // applied bias U [V]
  double contact_potential = 0.0;      // contact potential difference U_cpd [V]
  double relative_permittivity = 1.0;  // eps_r of the medium [-] (air ~ 1)
  double min_gap = 0.3e-9;             // gap [m] below which the force is held
};

// Sphere approximation of Hudlet et al. (1998, Eur. Phys. J. B 2, 5):
//   F = -pi eps0 eps_r R^2 (U - U_cpd)^2 / (D (D + R))  [N] (attractive),
// which tends to the parallel-plate-like -pi eps0 eps_r R U^2 / D for D << R
// and to a point charge ~ 1/D^2 for D >> R. Constructor throws
// InvalidParameter ("radius", "voltage", "contact_potential",
// "relative_permittivity", "min_gap").
class ElectrostaticSpherePlane {
 public:
  explicit ElectrostaticSpherePlane(const ElectrostaticParameters& params);
  // Force [N] at gap D [m]; below min_gap the force at min_gap; NaN gives 0.
  // Real-time safe.
  double force(double gap) const noexcept;

 private:
  ElectrostaticParameters p_;
};

}  // namespace telenano::physics
