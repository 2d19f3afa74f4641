// The quasi-static statics of an object pushed by the AFM tip on a substrate
// (docs/objects.md, "Pushing", its cases A.1-A.3 and their sources):
// the lateral loads at which a sphere slides, rolls or spins and a rod
// rotates or translates, the peak bending strain of a pushed rod, and the
// mode the lowest threshold selects. Pure functions, SI units, real-time
// safe (noexcept, no allocation).
#pragma once

#include <cstdint>
#include <string_view>

namespace telenano::objects {

// What an object is doing (docs/objects.md, "Modes").
enum class PushMode : std::uint8_t {
  kStuck = 0,     // below every static threshold: it stays
  kSliding = 1,   // a sphere slides on the substrate
  kRolling = 2,   // a sphere rolls
  kSpinning = 3,  // a sphere spins about the substrate normal
  kRotating = 4,  // a rod rotates about its friction pivot (A.2)
  kBending = 5,   // a rod pushed near mid-length translates, bent (A.3)
  kBroken = 6,    // a rod broke in this push (A.3); its pieces carry on
};
std::string_view mode_name(PushMode mode) noexcept;

// A rod pushed within this fraction of its length from its centre bends
// (A.3) rather than turning about its pivot (A.2) [-].
inline constexpr double kCentralPushFraction = 0.05;

// DMT pull-off of a sphere of reduced radius R* on a flat, 2 pi W R* [N]
// (Derjaguin, Muller & Toporov 1975; notes A.1).
double dmt_pull_off(double work_of_adhesion, double reduced_radius) noexcept;
// Reduced radius R1 R2 / (R1 + R2) [m]; a flat is R2 = infinity (notes A.1).
double reduced_radius(double r1, double r2) noexcept;
// Load of a particle on the substrate N_s = m g + F_ad,s + F_z [N], F_z the
// tip's push down (negative: a pull up); >= 0 (notes A.1).
double substrate_load(double weight, double adhesion, double push_down) noexcept;
// DMT contact radius under the total load N_s: a^3 = R N_s / K, K = 4/3 E* [m]
// (Johnson, Contact Mechanics, 1985, eq. 5.3a, the DMT load including adhesion).
double dmt_contact_radius(double radius, double load, double reduced_modulus) noexcept;

// Sphere slides when F_x >= mu_s N_s [N] (Sitti & Hashimoto 2000; notes A.1).
double slide_threshold(double friction, double substrate_load) noexcept;
// Sphere rolls when the moment of the push about the substrate contact point,
// F_x h, exceeds xi N_s plus mu_t N_t R_p when the tip must slip on the turning
// sphere: F_x >= (xi N_s + mu_t N_t R_p) / h [N] (notes A.1, derived).
// h <= 0: infinity.
double roll_threshold(double rolling_distance, double substrate_load, double push_height, double tip_friction,
                      double tip_load, double particle_radius) noexcept;
// Sphere spins when F_x e >= M_spin = (3 pi/16) mu_s N_s a_s (Hertzian
// pressure; notes A.1, derived): F_x >= M_spin / e [N]; e = 0: infinity.
double spin_threshold(double friction, double substrate_load, double contact_radius, double arm) noexcept;

struct SphereThresholds {
  double slide = 0.0;  // [N]
  double roll = 0.0;   // [N]
  double spin = 0.0;   // [N]
};
// The lowest threshold wins (notes A.1): the mode it names and its load [N].
PushMode lowest_sphere_mode(const SphereThresholds& t) noexcept;
double lowest_sphere_threshold(const SphereThresholds& t) noexcept;

// Rod of length L, friction per length f [N/m], pushed normal to its axis at
// e from its centre: it turns about a pivot once P >= f (sqrt(L^2 + 4 e^2) -
// 2 e) [N] (notes A.2, derived; e = 0 gives the translation f L).
double rod_rotation_threshold(double friction_per_length, double length, double arm) noexcept;
// The pivot's position along the axis from the centre, c = -P / (2 f) [m],
// on the far side of the push (negative for a push at e > 0; notes A.2).
double rod_pivot(double friction_per_length, double push) noexcept;
// Second moment of a tube's section, pi (r_o^4 - r_i^4) / 4 [m^4]; r_i = 0: solid.
double tube_second_moment(double outer_radius, double inner_radius) noexcept;
// Peak bending strain of a whole rod sliding under a central push P with
// uniform friction P / L: eps = P L r_o / (8 E I) [-] (notes A.3, derived).
// It is the central case (e = 0) of rod_push_peak_strain below, kept for
// the callers that push at mid-length.
double rod_peak_strain(double push, double length, double outer_radius, double youngs_modulus,
                       double second_moment) noexcept;
// Peak bending moment |M|max [N m] of a rigid rod on [-L/2, L/2] pushed
// normal to its axis by P at x = e and held by friction that reverses at the
// A.2 pivot c = -(sqrt(L^2 + 4 e^2) - 2|e|)/2 sgn(e): q = -q0 on the push's
// side of c, +q0 beyond it, with q0 = P / (sqrt(L^2 + 4 e^2) - 2|e|), the
// friction per length P mobilises (= f at the rotation threshold P = f (...),
// where c = -P / (2 f)). The load is in force and moment balance for every
// P; past the threshold q0 > f stands for the load the quasi-static model
// does not resolve, as A.3's P / L does past f L. Euler-Bernoulli statics (Gere, Mechanics of Materials, ch. 4: V = int
// q, M = int V from the free end) give, with s = L/2 - |c| and e >= 0,
//   M_max = q0 max(s^2, (L/2 - e)^2 / 2),
// s^2 at the zero of the shear x = 2c + L/2 (always between c and e), the
// second under the push. e = 0: c = -L/2, q0 = P/L, M_max = P L/8 (A.3, the
// value rod_peak_strain uses). Symmetric in the sign of e; |e| > L/2 is
// taken as L/2 (notes A.2, A.3; derived).
double rod_push_peak_moment(double push, double length, double arm) noexcept;
// Peak bending strain of that rod, eps = M_max r_o / (E I) [-]; arm = 0 is
// rod_peak_strain's P L r_o / (8 E I).
double rod_push_peak_strain(double push, double length, double arm, double outer_radius, double youngs_modulus,
                            double second_moment) noexcept;

// Adhesion per length of a cylinder of radius R on a flat at contact,
// A sqrt(R) / (8 sqrt(2) D0^(5/2)), D0 = 0.165 nm [N/m] (Israelachvili,
// Intermolecular and Surface Forces, 3rd ed., Table 13.1, cylinder-flat).
double cylinder_adhesion_per_length(double hamaker, double radius) noexcept;

}  // namespace telenano::objects
