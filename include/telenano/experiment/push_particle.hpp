// push-particle (docs/objects.md, "Experiments"): a nanoparticle pushed
// through the whole pipeline. The scripted operator brings the tip beside a
// sphere on the substrate (apex `apex_height` above it, `gap` from the
// sphere's side) and moves the master so that the tip goes `push` along +x.
// The summary holds the lateral tip force the sensor gave when the sphere
// broke away, beside the quasi-static threshold the model predicts for this
// geometry (predict_break_away), the mode the sphere moved in and how far it went.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "telenano/experiment/config.hpp"
#include "telenano/experiment/touch.hpp"
#include "telenano/experiment/trace.hpp"
#include "telenano/objects/object_world.hpp"

namespace telenano::experiment {

// The model's break-away load for a sphere (its state from the world) pushed
// by a tip sphere of radius `tip_radius` whose centre is `tip_centre_height`
// [m] above the substrate the sphere rests on (at z = sphere bottom), along
// the line of centres: the lateral load [N] at which the lowest of the slide
// and roll thresholds (objects/pushing.hpp) is reached, with the substrate
// load carrying the push's downward part. docs/objects.md gives the formula.
struct BreakAwayPrediction {
  double lateral_force = 0.0;                          // [N]
  objects::PushMode mode = objects::PushMode::kStuck;  // the threshold that wins
  double push_angle = 0.0;                             // line of centres below the horizontal [rad]
};
BreakAwayPrediction predict_break_away(const objects::ObjectState& sphere, const objects::ObjectWorldParameters& world,
                                       double tip_radius, double tip_centre_height);

struct PushParticleResult {
  std::vector<TraceRow> trace;
  double critical_force_N = 0.0;            // lateral load of the push that broke the sphere away [N]
  double sensed_critical_force_N = 0.0;     // the sensor's reading of it (median of the first pushes) [N]
  double predicted_critical_force_N = 0.0;  // predict_break_away's lateral force [N]
  std::string predicted_mode;               // its mode
  std::string mode;                         // "sliding", "rolling", "spinning" or "stick-slip"
  double push_distance_m = 0.0;             // commanded tip travel [m]
  double distance_m = 0.0;                  // the sphere's displacement along +x [m]
  double lateral_deviation_m = 0.0;         // its largest |displacement along y| [m]
  std::uint64_t slip_events = 0;            // stuck -> moving transitions of the sphere
  double break_away_t = -1.0;               // loop time of the break-away [s] (-1: it never moved)
  runtime::StackConfig stack;               // the stack the run used (device "replay" repeats it)
};

// Writes trace.csv (with object_x_m, object_y_m), summary.json, force.png,
// before.png and after.png (2-D views) and session.tnrec into `out` when it is
// not empty. Throws InvalidParameter for a bad [push_particle] value, what the
// stack throws, FileError, and what `progress` throws.
PushParticleResult run_push_particle(const ExperimentConfig& config, const std::filesystem::path& out,
                                     const Progress& progress = {});

}  // namespace telenano::experiment
