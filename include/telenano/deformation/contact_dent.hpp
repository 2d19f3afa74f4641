// From the contact mechanics to the dent the fuzzy rules draw: the contact
// radius a (which sets the spread, q = k a) and the depth d0 (the
// indentation) of a sphere of radius R on the sample, SI units.
//
// Why these two numbers: inside the contact the surface follows the tip,
// u_z(r) = delta - r^2/(2R) for r <= a (any sphere contact: Hertz, JKR, MD),
// so the depth under the apex is the indentation delta and the lateral size of
// the dent scales with a. At the same load a softer sample gives a larger a
// (Hertz: a = (3 P R / (4 E*))^(1/3)) and a deeper dent (d0 = a^2 / R): soft
// surfaces deform wider at small force, as the paper asks. At the same depth
// Hertz gives a = sqrt(R d0) whatever the material; adhesion (Maugis-Dugdale)
// widens the contact more on softer samples, so the MD functions keep the
// paper's "with the same depth, soft surfaces give wider deformed areas".
#pragma once

#include <optional>
#include <string>

#include "telenano/physics/maugis_dugdale.hpp"

namespace telenano::deformation {

struct Dent {
  double contact_radius = 0.0;  // a [m]
  double depth = 0.0;           // d0 = indentation delta [m]; < 0 under tension (MD), drawn as no dent
};

// Hertz at load P [N] (0 for P <= 0 or NaN) for tip radius R [m] and reduced
// modulus E* [Pa]: a = (3 P R / (4 E*))^(1/3), d0 = a^2 / R. Real-time safe.
Dent hertz_dent_at_load(double load, double radius, double reduced_modulus) noexcept;

// Hertz at indentation d0 [m] (0 for d0 <= 0 or NaN): a = sqrt(R d0). Real-time safe.
Dent hertz_dent_at_depth(double depth, double radius) noexcept;

// Maugis-Dugdale under load control at P [N] on the stable branch. Not
// real-time safe: throws InvalidParameter("load") below the pull-off force.
Dent md_dent_at_load(const physics::MaugisDugdaleContact& contact, double load);

// Maugis-Dugdale at indentation d0 [m] on the attached branch (the tip is in
// contact, as in the haptic loop after jump-in): a from the exact solution.
// d0 below the jump-off indentation (or NaN) gives {0, 0}; beyond the model's
// range it is clamped. Real-time safe.
Dent md_dent_at_depth(const physics::MaugisDugdaleContact& contact, double depth) noexcept;

// A dent asked for by its tip and sample, as `telenano deform` takes them.
struct DentRequest {
  double radius = 30e-9;                 // tip radius R [m] (the paper's Si tip)
  std::string tip_material = "Si";       // physics::material() name
  std::string material;                  // sample from the table: a Maugis-Dugdale dent
  std::optional<double> youngs_modulus;  // or the sample's E [Pa] ...
  std::optional<double> poisson;         // ... and nu [-]: a Hertz dent
  std::optional<double> depth;           // the indentation d0 [m], or ...
  std::optional<double> load;            // ... the load P [N] (needs the sample)
};

// The Lennard-Jones equilibrium distance of a table pair's Maugis-Dugdale
// contact, z0 [m]: the paper's value for Si on Si (Sec. 4.2.2).
inline constexpr double kTableZ0 = 0.3e-9;

struct DentChoice {
  Dent dent;
  const char* model = "";  // "maugis-dugdale" or "hertz"
};

// The dent the contact mechanics gives: Maugis-Dugdale for a sample from the
// materials table (work of adhesion from the pair's combined Hamaker
// constant, z0 = kTableZ0), Hertz for a sample given by E and nu, Hertz at
// the depth when no sample is given. Throws InvalidParameter naming
// "radius", "tip_material", "material", "youngs_modulus", "poisson", "depth"
// or "load" (a load below the pull-off, a sample given twice or half).
DentChoice choose_dent(const DentRequest& request);

}  // namespace telenano::deformation
