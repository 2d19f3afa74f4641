// The figures of a Maugis-Dugdale tip-sample pair as named key-value
// documents, and the inverse problem: the work of adhesion w and the
// Lennard-Jones distance z0 from a measured pull-off force and jump-in
// separation.
//
// The documents are what `telenano contact md --json` prints and what the
// Python API (telenano.contact_md) returns: both call these functions, so
// their keys cannot drift apart. Setup-time (allocate); not real-time safe.
#pragma once

#include <cstddef>

#include <nlohmann/json_fwd.hpp>

#include "telenano/physics/contact_hertz_dmt_jkr.hpp"
#include "telenano/physics/force_curve.hpp"
#include "telenano/physics/maugis_dugdale.hpp"

namespace telenano::physics {

// The SI pair's figures: lambda, reduced_modulus [Pa], sigma0 [Pa], h0 [m],
// pull_off_force [N], jump_in_separation and jump_off_separation [m], and
// the Johnson-Greenwood units force_unit [N], radius_unit and
// displacement_unit [m].
nlohmann::json md_report(const MaugisDugdaleContact& model);

// A curve's summary: samples, pull_off_force [N], max_repulsive_force [N],
// jump_in_separation and jump_off_separation [m], hysteresis_energy [J].
nlohmann::json curve_report(const ForceCurveSummary& summary, std::size_t samples);

// The nondimensional characteristic points of one lambda (Johnson-Greenwood
// units): P_c, A_c (load control), delta_off, P_off, delta_in, P_in.
nlohmann::json md_points_report(const MdCharacteristicPoints& points);

// What fit_adhesion found.
struct AdhesionFit {
  double work_of_adhesion = 0.0;    // w [J/m^2]
  double z0 = 0.0;                  // Lennard-Jones equilibrium distance [m]
  double lambda = 0.0;              // Maugis' parameter of the fitted pair [-]
  double pull_off_force = 0.0;      // the fitted model's pull-off force [N] (< 0)
  double jump_in_separation = 0.0;  // the fitted model's jump-in separation h0 [m]
  int iterations = 0;               // model evaluations of the w search
};

// w and z0 of the MD pair (radius [m], tip and sample E [Pa] and nu) whose
// load-controlled pull-off force is `pull_off_force` [N] (< 0) and whose
// approach jumps in at `jump_in_separation` [m] (> 0), as a rigid force
// curve (contact md --sweep, summarize) reads them off. The jump-in is the
// Dugdale range h0 = 9 sqrt(3) z0 / 16 whatever w is, which gives z0; w
// then follows by a bracketed bisection on log w, the pull-off force
// growing monotonically with w at fixed z0, until w is known to 1e-12
// relative (about 40 model builds, a few milliseconds). Throws InvalidParameter naming "pull_off_force" or
// "jump_in_separation" for a value that is not finite or of the wrong sign
// (or that no w in [1e-6, 1e3] J/m^2 reaches), and what
// MaugisDugdaleContact throws for the bodies ("radius", "tip.E", ...).
AdhesionFit fit_adhesion(double radius, const ElasticBody& tip, const ElasticBody& sample, double pull_off_force,
                         double jump_in_separation);

}  // namespace telenano::physics
