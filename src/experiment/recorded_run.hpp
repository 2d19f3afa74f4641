// What the experiments that run a scripted stack share: its ticks, a run
// recorded into session.tnrec, and summary.json. Private to the module.
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "telenano/experiment/touch.hpp"
#include "telenano/experiment/trace.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::experiment {

// Ticks of a stack's scripted motion of `seconds` at `rate` [Hz].
std::size_t ticks_for(double seconds, double rate);

// Runs `ticks` ticks with the session recorded into out/session.tnrec (not
// recorded when `out` is empty); the trace of every tick. Reports progress.
std::vector<TraceRow> run_recorded(runtime::TeleopStack& stack, std::size_t ticks, const std::filesystem::path& out,
                                   const Progress& progress);

// Writes `doc` as indented JSON. Throws FileError.
void write_json(const nlohmann::json& doc, const std::filesystem::path& path);

}  // namespace telenano::experiment
