// The exact Maugis-Dugdale (MD) solution for an adhesive elastic sphere on a
// flat (Maugis 1992; Johnson & Greenwood 1997), with the free/attached contact
// state that makes approach and retract follow different branches.
//
// Units: everything in MaugisDugdale is nondimensional in Johnson-Greenwood's
// units (see contact_hertz_dmt_jkr.hpp): A contact radius, C outer radius of
// the Dugdale cohesive zone, Pbar load (> 0 repulsive), Deltabar indentation
// (= -separation / displacement unit). MaugisDugdaleContact wraps it in SI.
//
// The model (docs/physics.md derives and discusses it):
//   contact branch, parametrised by m = C/A in (1, inf) (A -> 0 as m -> inf):
//     (i)   (lambda A^2/2)[(m^2-2) acos(1/m) + sqrt(m^2-1)]
//           + (4 lambda^2 A/3)[sqrt(m^2-1) acos(1/m) - m + 1] = 1
//     (ii)  Pbar = A^3 - lambda A^2 [sqrt(m^2-1) + m^2 acos(1/m)]
//     (iii) Deltabar = A^2 - (4/3) A lambda sqrt(m^2-1)
//   non-contact branch (A = 0, gap h0bar at r = C, uniform tension over r < C):
//     -Deltabar = h0bar - C^2/2 + Cstar C,  Pbar = -(pi lambda/2) C^2,
//     h0bar = 2/(pi lambda), Cstar = 8 lambda/(3 pi);
//   it meets the contact branch (m -> inf) continuously in force and Deltabar.
//
// Displacement control (the haptic case): the equilibrium curve, followed from
// C = 0 through the junction to A -> inf, has one minimum of Deltabar, the
// jump-off point; beyond it Deltabar increases and the states are stable
// under fixed grips (the "attached" branch). Rules applied by force():
//   free and Deltabar <  -h0bar       -> Pbar = 0 (no cohesive zone yet);
//   free and Deltabar >= -h0bar       -> jump in: attached (gap reached h0);
//   attached and Deltabar >= delta_off -> the attached branch;
//   attached and Deltabar <  delta_off -> jump off: free, Pbar = 0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "telenano/physics/contact_hertz_dmt_jkr.hpp"

namespace telenano::physics {

// Mutable contact state of one tip-sample pair, owned by the caller (one per
// loop). Plain data: copying it is a snapshot.
struct MdContactState {
  bool attached = false;             // on the attached (cohesive-zone) branch
  std::uint32_t invalid_inputs = 0;  // NaN separations seen (answered with zero force)
  std::uint32_t clamped_inputs = 0;  // indentations beyond the model's range (clamped)
};

// One point of the displacement-controlled solution.
struct MdDisplacementPoint {
  double P = 0.0;  // load Pbar [-], > 0 repulsive
  double A = 0.0;  // contact radius [-], 0 when not in contact
  double C = 0.0;  // cohesive-zone outer radius [-], 0 when free
  // Slope dPbar/dDeltabar of the attached branch at this point [-] (< 0 on
  // the non-contact part, where the cohesive zone grows; > 0 once the
  // repulsion wins; 0 when free). Large at the fold,
  // where P ~ sqrt(Deltabar - delta_off), but finite; 0 exactly at the
  // junction, where the contact parametrisation cannot resolve it. A solver's
  // Newton slope, not a result: to ~1e-7 relative on the fast path.
  double dP = 0.0;
  bool attached = false;  // state after this call
  bool jumped = false;    // this call changed the state (jump-in or jump-off)
};

// One point of the contact branch.
struct MdBranchPoint {
  double A = 0.0;      // contact radius [-]
  double P = 0.0;      // load Pbar [-]
  double delta = 0.0;  // indentation Deltabar [-]
  double m = 0.0;      // C / A [-], > 1
};

// The characteristic points of the solution for one lambda.
struct MdCharacteristicPoints {
  // Load control: pull-off at the minimum of Pbar along the contact branch.
  double P_c = 0.0, A_c = 0.0, delta_c = 0.0, m_c = 0.0;
  // Displacement control: jump-off at the minimum of Deltabar (A_off = 0 when
  // it lies on the non-contact branch, small lambda).
  double delta_off = 0.0, P_off = 0.0, A_off = 0.0;
  // Jump-in at Deltabar = -h0bar onto the attached branch.
  double delta_in = 0.0, P_in = 0.0, A_in = 0.0;
  // Junction of the non-contact and contact branches (A = 0, m = inf).
  double delta_junction = 0.0, P_junction = 0.0, C_junction = 0.0;
  bool off_on_noncontact = false;  // jump-off lies on the non-contact branch
};

// Read-only MD model for one lambda. Built at setup (allocates its table,
// throws); all const member functions marked noexcept are real-time safe.
class MaugisDugdale {
 public:
  // lambda [-] > 0 (Maugis' transition parameter). table_nodes >= 64: size of
  // the per-lambda starting-guess table of the fast path. Throws
  // InvalidParameter("lambda") and telenano::Error if the table cannot be built.
  explicit MaugisDugdale(double lambda, std::size_t table_nodes = 1024);

  double lambda() const noexcept { return lambda_; }
  // Dugdale range h0 in displacement units, 2/(pi lambda) [-].
  double h0_bar() const noexcept { return h0_; }
  const MdCharacteristicPoints& points() const noexcept { return pts_; }
  // Largest indentation Deltabar handled; larger inputs are clamped to it.
  double max_indentation_bar() const noexcept { return delta_cap_; }

  // Contact-branch point for m > 1 (m <= 1 or NaN gives m = 1 + 1e-12).
  // Real-time safe.
  MdBranchPoint contact_point(double m) const noexcept;

  // Load control on the stable contact branch (A >= A_c): the contact radius,
  // indentation and m at load Pbar >= P_c. Not real-time safe: throws
  // InvalidParameter("load") for Pbar < P_c (the sphere has pulled off), NaN
  // or beyond the range of max_indentation_bar().
  MdBranchPoint solve_load(double load_bar) const;

  // Displacement control with state (see the rules above): the fast exact
  // path (table guess + one Newton correction, more if needed), accurate to
  // ~1e-12 in Pbar. NaN input: zero force, state kept, invalid_inputs counted.
  // Deltabar > max_indentation_bar(): clamped, clamped_inputs counted.
  // Deltabar = -inf is "far away" (free); +inf is clamped. Real-time safe.
  MdDisplacementPoint force(double delta_bar, MdContactState& state) const noexcept;
  // The same with a plain safeguarded Newton/bisection solve from the middle
  // of the bracket (the benchmark's reference). Real-time safe.
  MdDisplacementPoint force_newton(double delta_bar, MdContactState& state) const noexcept;

  // The attached-branch point at Deltabar >= delta_off, no state (fast path).
  MdDisplacementPoint attached_point(double delta_bar) const noexcept;

  // Largest |theta_table - theta_exact| / theta found at table midpoints when the
  // table was built (a self-check, the Newton correction removes it).
  double table_relative_error() const noexcept { return table_error_; }

 private:
  template <bool Fast>
  MdDisplacementPoint evaluate(double delta_bar, MdContactState& state) const noexcept;
  MdDisplacementPoint noncontact_point(double delta_bar) const noexcept;
  MdDisplacementPoint contact_fast(double delta_bar) const noexcept;
  MdDisplacementPoint contact_newton(double delta_bar) const noexcept;
  double table_theta(double delta_bar) const noexcept;

  double lambda_;
  double h0_;
  double c_star_;       // maximum of the non-contact Deltabar(C) curve, 8 lambda/(3 pi)
  double theta_start_;  // theta at the start of the stable contact part (fold or junction)
  double theta_low_;    // theta at max_indentation_bar()
  double delta_start_;  // Deltabar at theta_start_
  double delta_cap_;    // max_indentation_bar()
  double u_step_;       // table spacing in u = q/(q + q0), q = sqrt(Deltabar - delta_start_)
  double table_error_ = 0.0;
  std::vector<double> theta_;   // table: theta at node i
  std::vector<double> dtheta_;  // table: d theta / d u at node i
  MdCharacteristicPoints pts_;
};

// ---- SI wrapper ------------------------------------------------------------

// Setup parameters of a tip-sample pair. Give exactly one of sigma0 and z0.
struct MaugisDugdaleParameters {
  double radius = 0.0;            // tip radius R [m]
  ElasticBody tip;                // tip E [Pa], nu [-]
  ElasticBody sample;             // sample E [Pa], nu [-]
  double work_of_adhesion = 0.0;  // w [J/m^2]
  double sigma0 = 0.0;            // Dugdale stress [Pa] (0: derive from z0)
  double z0 = 0.0;                // Lennard-Jones equilibrium distance [m] (0: use sigma0);
                                  // sigma0 = 16 w / (9 sqrt(3) z0), h0 = w/sigma0 = 0.974 z0
};

// The SI result of one force evaluation.
struct ContactForce {
  double force = 0.0;           // normal force on the tip [N], > 0 repulsive (pushes the tip away)
  double contact_radius = 0.0;  // a [m]
  bool attached = false;        // state after the call
  bool jumped = false;          // the state changed during this call
};

// The MD model in SI units. Setup (constructor) may allocate and throws
// InvalidParameter naming the field ("radius", "tip.E", "tip.nu", "sample.E",
// "sample.nu", "work_of_adhesion", "sigma0", "z0").
class MaugisDugdaleContact {
 public:
  explicit MaugisDugdaleContact(const MaugisDugdaleParameters& params);

  double lambda() const noexcept { return model_.lambda(); }
  double reduced_modulus() const noexcept { return e_star_; }                   // E* [Pa]
  double sigma0() const noexcept { return sigma0_; }                            // Dugdale stress [Pa]
  double h0() const noexcept { return units_.displacement * model_.h0_bar(); }  // range [m]
  const AdhesiveUnits& units() const noexcept { return units_; }
  const MaugisDugdale& model() const noexcept { return model_; }

  // Load-controlled pull-off force [N] (negative: tensile).
  double pull_off_force() const noexcept { return units_.force * model_.points().P_c; }
  // Separation [m] at which the approach jumps in (= h0) and the retract jumps off.
  double jump_in_separation() const noexcept { return -units_.displacement * model_.points().delta_in; }
  double jump_off_separation() const noexcept { return -units_.displacement * model_.points().delta_off; }

  // Force at rigid-body separation [m] (> 0 apart, < 0 indented), updating the
  // state. Real-time safe; NaN separation: zero force, counted in the state.
  ContactForce force(double separation, MdContactState& state) const noexcept;

 private:
  AdhesiveUnits units_;
  double e_star_;
  double sigma0_;
  MaugisDugdale model_;
};

// Dugdale stress equivalent to a Lennard-Jones law with equilibrium distance
// z0 [m] and the same work of adhesion w [J/m^2]: 16 w / (9 sqrt(3) z0) [Pa].
double lennard_jones_dugdale_stress(double work_of_adhesion, double z0) noexcept;

// Maugis' lambda = 2 sigma0 (R / (pi w K^2))^(1/3) [-] from SI values.
double maugis_lambda(double sigma0, double radius, double work_of_adhesion, double K) noexcept;

}  // namespace telenano::physics
