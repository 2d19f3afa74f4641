// Non-retarded van der Waals force between a sphere and a flat half-space
// (Hamaker 1937), the long-range attraction felt before contact.
#pragma once

namespace telenano::physics {

// Setup parameters; validated by VanDerWaalsSpherePlane's constructor.
struct VanDerWaalsParameters {
  double hamaker = 0.0;      // Hamaker constant A_H [J] (~1e-19 for Si/Si in air)
  double radius = 0.0;       // sphere radius R [m]
  double cutoff = 0.165e-9;  // separation D0 [m] below which the force is held
                             // constant (contact; Israelachvili's 0.165 nm)
};

// F(D) = -(2 A_H R^3) / (3 D^2 (D + 2R)^2) [N] (attractive < 0), exact for a
// sphere of radius R at gap D, which tends to Derjaguin's -A_H R/(6 D^2) for
// D << R. Constructor throws InvalidParameter ("hamaker", "radius", "cutoff").
class VanDerWaalsSpherePlane {
 public:
  explicit VanDerWaalsSpherePlane(const VanDerWaalsParameters& params);
  // Force [N] at gap D [m]; D below the cutoff (and NaN) give the force at the
  // cutoff (NaN: 0). Real-time safe.
  double force(double gap) const noexcept;
  // Interaction energy [J] at gap D [m] (exact sphere-plane), held like force().
  double energy(double gap) const noexcept;

 private:
  VanDerWaalsParameters p_;
};

}  // namespace telenano::physics
