// The experiments by name, as `telenano experiment NAME --json` and the
// Python API (telenano.run_experiment) run them: the default configuration
// each starts from, and the run with its summary document and its lines of
// text. Both callers go through run_named, so the summary's keys cannot drift
// apart. Not real-time safe.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "telenano/experiment/config.hpp"
#include "telenano/experiment/loop_times.hpp"
#include "telenano/experiment/touch.hpp"

namespace telenano::experiment {

// touch-z, touch-xy, deform-sequence, loop-times, push-particle, push-rod, drift.
const std::vector<std::string>& experiment_names();

// The configuration an experiment starts from without --config:
// push_rod_config() for push-rod, drift_config() for drift, push_config()
// for push-particle, paper_config() for the others. Throws
// InvalidParameter ("NAME") for an unknown name.
ExperimentConfig default_config(std::string_view name);

// The outcome of run_named.
struct NamedRun {
  nlohmann::json summary;  // the keys of `telenano experiment NAME --json`, "out" included
  std::string text;        // the human-readable lines the command prints without --json
};

// Runs experiment `name` on `config`, writing its files into `out` (its
// summary.json and figures, as the experiment's header says). `graphics`
// times the viewer's frames for loop-times' graphics row (empty: no such
// row). Throws InvalidParameter ("NAME") for an unknown name and what the
// experiment throws.
NamedRun run_named(std::string_view name, const ExperimentConfig& config, const std::filesystem::path& out,
                   const Progress& progress = {}, const FrameTimer& graphics = {});

}  // namespace telenano::experiment
