// The loop-times experiment (the paper's Table 1): the haptic loop, the
// graphics loop and the force calculation measured on this machine, next to
// the paper's 1 ms, 31.5 ms and 6 us.
//
// - haptic loop: the Session's real-time thread at the configured rate for
//   `haptic_seconds`, the whole pipeline with the simulated AFM: its period
//   (mean and p99 of the period error) and the tick's own time;
// - force calculation: one tip-sample force evaluation of the simulated AFM
//   (closest point of the height map to the tip sphere, the Maugis-Dugdale +
//   van der Waals equilibrium), timed over an approach into contact on the
//   configured surface, per call;
// - graphics loop: one rendered frame of the 3-D view of a 200 x 200 scan (the
//   paper's size) with the deformation patch upload, when the viewer is built.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "telenano/experiment/config.hpp"

namespace telenano::experiment {

struct LoopTimeRow {
  std::string name;      // "haptic loop", "haptic tick", "graphics loop", "force calculation"
  double paper_s = 0.0;  // the paper's figure [s] (0: none given)
  double p50_s = 0.0;    // median here [s]
  double p99_s = 0.0;    // 99th percentile here [s]
  std::string note;      // what exactly was measured
};

struct LoopTimesResult {
  std::vector<LoopTimeRow> rows;
  bool realtime = false;     // the haptic thread got SCHED_FIFO
  std::uint64_t missed = 0;  // missed haptic deadlines
};

// Times one frame of the graphics loop [s] per call; empty when no viewer is built.
using FrameTimer = std::function<std::vector<double>(std::size_t frames)>;

struct LoopTimesParams {
  double haptic_seconds = 3.0;      // [s]
  std::size_t force_calls = 20000;  // force evaluations timed
  std::size_t frames = 120;         // frames timed
  FrameTimer graphics;              // the viewer's frame timer, or empty
};

// Runs the measurements; writes table.md and summary.json into `out` when not empty.
LoopTimesResult run_loop_times(const ExperimentConfig& config, const LoopTimesParams& params,
                               const std::filesystem::path& out);

}  // namespace telenano::experiment
