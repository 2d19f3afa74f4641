// push-rod (docs/objects.md, "Experiments"): a nanotube lying along x pushed
// along +y by the tip, twice, each from rest: at end_arm x length from its
// centre (A.2: it turns about its friction pivot) and at its middle (A.3: it
// bends as a beam held by friction, and breaks past its breaking strain).
// The summary holds what happened beside the statics' thresholds for it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "telenano/experiment/config.hpp"
#include "telenano/experiment/touch.hpp"
#include "telenano/experiment/trace.hpp"

namespace telenano::experiment {

struct PushRodResult {
  double rotation_deg = 0.0;        // the end push: the axis' turn in the x-y plane [deg]
  bool end_broken = false;          // the end push broke it (the statics say it should not)
  double end_peak_force_N = 0.0;    // the end push: the largest lateral force on the tip, along y (truth) [N]
  double max_bending_strain = 0.0;  // the middle push: the largest peak bending strain of the rod [-]
  bool broken = false;              // the middle push broke it
  std::size_t pieces = 1;           // rods after the middle push
  // The statics for this rod (docs/objects.md, objects/pushing.hpp), with
  // the friction per length the world derived for it and no push down:
  double predicted_rotation_load_N = 0.0;     // A.2's P = f (sqrt(L^2 + 4 e^2) - 2 e) at the end push's arm
  double predicted_translation_load_N = 0.0;  // f L, the middle push's
  // The end push's peak load from the bending chain's own statics (the
  // world alone, the tip carried along): what a flexible tube holds, at
  // most predicted_rotation_load_N (the rigid rod's) [N].
  double predicted_chain_rotation_load_N = 0.0;
  double predicted_end_strain = 0.0;     // peak strain of the turning rod at its threshold
  double predicted_middle_strain = 0.0;  // A.3's P L r / (8 E I) at P = f L
  double breaking_strain = 0.0;          // the material's [-]
  std::vector<TraceRow> end_trace, middle_trace;
};

// Writes summary.json, end_trace.csv, middle_trace.csv and the frames
// end_before.png, end_after.png, middle_before.png, middle_after.png into `out`
// when it is not empty. Throws InvalidParameter for a bad [push_rod] value,
// what the stack throws, FileError, and what `progress` throws.
PushRodResult run_push_rod(const ExperimentConfig& config, const std::filesystem::path& out,
                           const Progress& progress = {});

}  // namespace telenano::experiment
