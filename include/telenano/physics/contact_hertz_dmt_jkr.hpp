// Elastic sphere-on-flat contact: the combined modulus of two bodies and the
// classical Hertz, DMT and JKR solutions, the limits between which
// Maugis-Dugdale (maugis_dugdale.hpp) interpolates.
//
// Sign conventions shared by every contact model here:
//   load P [N]          > 0 compressive (repulsive), < 0 tensile (adhesive pull);
//   indentation delta [m] = -separation, > 0 when the undeformed sphere apex
//                         lies below the flat's surface (rigid-body approach);
//   contact radius a [m] >= 0.
// Nondimensional (Johnson-Greenwood 1997) units, used by the "bar" functions:
//   A = a / (pi w R^2 / K)^(1/3), Pbar = P / (pi w R),
//   Deltabar = delta / (pi^2 w^2 R / K^2)^(1/3),
// with w the work of adhesion [J/m^2], R the sphere radius [m] and K = (4/3) E*.
//
// All functions here are real-time safe (noexcept, no allocation) except the
// ones that validate parameters, which say so.
#pragma once

namespace telenano::physics {

// Elastic constants of one body.
struct ElasticBody {
  double youngs_modulus = 0.0;  // E [Pa]
  double poisson = 0.0;         // nu [-], in (-1, 0.5)
};

// Combined (reduced) modulus E* [Pa] of two bodies:
// 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2. Validates both bodies (not
// real-time safe): throws InvalidParameter naming `name1`/`name2` + ".E" or
// ".nu" for E <= 0, nu outside (-1, 0.5) or NaN.
double reduced_modulus(const ElasticBody& body1, const ElasticBody& body2, const char* name1 = "body1",
                       const char* name2 = "body2");

// K = (4/3) E* [Pa], the stiffness constant of Johnson-Greenwood's units.
constexpr double contact_modulus_K(double reduced_modulus_pa) noexcept { return 4.0 / 3.0 * reduced_modulus_pa; }

// The length, force and displacement units of the nondimensional formulation.
struct AdhesiveUnits {
  double radius = 0.0;        // a unit (pi w R^2 / K)^(1/3) [m]
  double force = 0.0;         // P unit pi w R [N]
  double displacement = 0.0;  // delta unit (pi^2 w^2 R / K^2)^(1/3) [m]
};
// Units for sphere radius R [m], work of adhesion w [J/m^2] > 0 and K [Pa].
// Validates (throws InvalidParameter "radius", "work_of_adhesion", "K").
AdhesiveUnits adhesive_units(double radius, double work_of_adhesion, double K);

// ---- Hertz (no adhesion) -------------------------------------------------
// Contact radius [m] under load P [N] >= 0 (0 for P <= 0): a^3 = R P / K.
double hertz_radius(double load, double radius, double K) noexcept;
// Load [N] at indentation delta [m]: P = K sqrt(R) delta^(3/2), 0 for delta <= 0.
double hertz_load(double indentation, double radius, double K) noexcept;

// ---- DMT (Derjaguin-Muller-Toporov; the lambda -> 0 limit of MD) ----------
// Nondimensional: Pbar = A^3 - 2, Deltabar = A^2 (adhesion acts outside the
// contact only, so the profile stays Hertzian); pull-off Pbar = -2 at A = 0.
// Contact radius A for load Pbar >= -2 (A = 0 below).
double dmt_contact_radius_bar(double load_bar) noexcept;
// Force Pbar at Deltabar under displacement control. In contact (Deltabar >=
// 0) the DMT law; outside, the rigid-sphere Dugdale attraction (Bradley with a
// step law of range h0bar = h0 / displacement unit): Pbar = -2 (1 + Deltabar /
// h0bar) for -h0bar < Deltabar < 0, and 0 beyond. Continuous, reversible.
double dmt_force_bar(double indentation_bar, double h0_bar) noexcept;

// ---- JKR (Johnson-Kendall-Roberts; the lambda -> infinity limit of MD) ----
// Nondimensional: Pbar = A^3 - sqrt(6 A^3), Deltabar = A^2 - (2/3) sqrt(6 A).
// Load-controlled pull-off Pbar = -1.5 at A^(3/2) = sqrt(6)/2; fixed-grips
// jump-off at A = (1/6)^(1/3) (where dDeltabar/dA = 0).
double jkr_load_bar(double contact_radius_bar) noexcept;
double jkr_indentation_bar(double contact_radius_bar) noexcept;
// Contact radius on the load-stable branch for Pbar >= -1.5 (NaN-free:
// returns the pull-off radius for Pbar < -1.5):
// A^(3/2) = (sqrt(6) + sqrt(6 + 4 Pbar)) / 2  (from A^3 - sqrt6 A^(3/2) - Pbar = 0).
double jkr_contact_radius_bar(double load_bar) noexcept;

}  // namespace telenano::physics
