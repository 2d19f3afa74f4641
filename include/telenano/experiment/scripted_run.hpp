// A teleoperation run along a trajectory of your own, ticked like the
// experiments tick theirs: the scripted operator -> bilateral controller ->
// simulated AFM -> force -> device, one tick after another on the calling
// thread (deterministic: the same simulated time as the real-time loop, the
// same result for the same configuration and seed). The Python API's
// telenano.run calls it. Not real-time safe.
#pragma once

#include <filesystem>
#include <vector>

#include "telenano/experiment/touch.hpp"
#include "telenano/experiment/trace.hpp"
#include "telenano/master/scripted_device.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::experiment {

// Runs `config` with the scripted device playing `waypoints` (frame D,
// relative to where the master engages; times from 0 [s]) until the last
// waypoint's time: ticks_for(last t, rate) ticks. When `out` is not empty
// the session is recorded into out/session.tnrec and the trace written to
// out/trace.csv. Returns the trace of every tick. Throws InvalidParameter for
// bad waypoints ("waypoints") and what TeleopStack throws.
std::vector<TraceRow> run_scripted(runtime::StackConfig config, std::vector<master::Waypoint> waypoints,
                                   const std::filesystem::path& out = {}, const Progress& progress = {});

}  // namespace telenano::experiment
