// Approach-retract force-separation curves through the Maugis-Dugdale model
// with contact state: what an AFM force-distance measurement records, and what
// the paper's operator felt in the z-direction touch experiment (Fig. 8).
#pragma once

#include <cstddef>
#include <vector>

#include "telenano/physics/maugis_dugdale.hpp"

namespace telenano::physics {

struct ForceCurveSample {
  double separation = 0.0;      // rigid-body tip-sample separation [m] (< 0 indented)
  double force = 0.0;           // normal force on the tip [N] (> 0 repulsive)
  double contact_radius = 0.0;  // a [m]
  bool attached = false;        // contact state after this sample
  bool approach = true;         // true on the approach leg, false on retract
};

// Approach from `start` [m] down to `end` [m] (end < start) and retract back,
// `points` samples per leg (>= 2), starting free. Setup-time helper
// (allocates the result; throws InvalidParameter "start", "end", "points").
std::vector<ForceCurveSample> approach_retract(const MaugisDugdaleContact& model, double start, double end,
                                               std::size_t points);

// The quantities read off a measured curve.
struct ForceCurveSummary {
  double pull_off_force = 0.0;       // most negative force on retract [N]
  double max_repulsive_force = 0.0;  // largest force [N]
  double jump_in_separation = 0.0;   // separation of the first attached approach sample [m]
  double jump_off_separation = 0.0;  // separation of the last attached retract sample [m]
  double hysteresis_energy = 0.0;    // work lost over the cycle, the area between the legs [J]
};
// Summary of a curve from approach_retract(). Separations are those of the
// samples, i.e. resolved to the sampling step.
ForceCurveSummary summarize(const std::vector<ForceCurveSample>& curve) noexcept;

}  // namespace telenano::physics
