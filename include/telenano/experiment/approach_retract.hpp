// The headless demo's two approach-retract touches, below the whole
// pipeline of touch.hpp: the exact Maugis-Dugdale contact alone, swept in
// separation; and the simulated AFM (stage, cantilever, bridge) driven
// straight down onto one point of a surface and back, as the paper's
// z-direction touch (Fig. 8) drives the instrument.
#pragma once

#include <string>
#include <vector>

#include "telenano/physics/force_curve.hpp"
#include "telenano/physics/maugis_dugdale.hpp"

namespace telenano::experiment {

// The paper's pair (Sec. 4.2.2, 5): a 30 nm Si tip on Si, E = 169 GPa,
// nu = 0.3, w = 0.48 J/m^2, z0 = 0.3 nm.
physics::MaugisDugdaleParameters paper_silicon_pair();

struct ModelCurveConfig {
  physics::MaugisDugdaleParameters contact = paper_silicon_pair();
  double start = 2e-9;        // approach start separation [m]
  double end = -1e-9;         // deepest point (negative: indentation) [m]
  std::size_t points = 3001;  // samples per leg
};

struct ModelCurve {
  double lambda = 0.0;                // Maugis' transition parameter [-]
  double sigma0 = 0.0;                // Dugdale stress [Pa]
  double h0 = 0.0;                    // range of the Dugdale zone [m]
  double model_pull_off_force = 0.0;  // load-controlled pull-off [N]
  double model_jump_in = 0.0;         // the model's jump-in separation [m]
  double model_jump_off = 0.0;        // ... and jump-off separation [m]
  std::vector<physics::ForceCurveSample> samples;
  physics::ForceCurveSummary summary;  // what the sampled curve shows
};

// The approach-retract of the contact model under displacement control.
// Throws InvalidParameter for a bad contact or sweep.
ModelCurve run_model_curve(const ModelCurveConfig& config);

struct InstrumentTouch {
  std::size_t xres = 0, yres = 0;                   // the touched map [px]
  double xreal = 0.0, yreal = 0.0;                  // ... and its size [m]
  double apex_x = 0.0, apex_y = 0.0, apex_z = 0.0;  // touched point: the highest of the map, in S [m]
  double jump_in_gap = 0.0;                         // undeflected tip-apex gap at jump-in [m]
  double pull_off_force = 0.0;                      // most attractive sensed force on retract [N] (< 0)
  double max_force = 0.0;                           // largest sensed repulsive force [N]
  double jump_off_gap = 0.0;                        // undeflected gap at jump-off [m]
  double kz = 0.0;                                  // the cantilever's normal stiffness [N/m]
};

// Loads `surface_spec` (a file or synthetic:NAME, surface::load_surface),
// puts the tip 5 nm above the map's highest point and drives the paper's
// instrument (docs/slave.md) down until the sensed force reaches
// `max_force` [N], then back past the pull-off, at 0.1 um/s with 10 kHz
// ticks. Throws InvalidParameter ("max_force", "surface") or Error (a fault
// of the instrument, no pull-off within the retract).
InstrumentTouch run_instrument_touch(const std::string& surface_spec, double max_force);

}  // namespace telenano::experiment
