#include "telenano/experiment/scripted_run.hpp"

#include <cmath>

#include "recorded_run.hpp"
#include "telenano/core/error.hpp"

namespace telenano::experiment {

std::vector<TraceRow> run_scripted(runtime::StackConfig config, std::vector<master::Waypoint> waypoints,
                                   const std::filesystem::path& out, const Progress& progress) {
  if (waypoints.empty()) throw InvalidParameter("waypoints", "(none)", "must hold at least one waypoint");
  const double end = waypoints.back().t;
  if (!std::isfinite(end) || end < 0.0 || end > 24 * 3600.0)
    throw InvalidParameter("waypoints", end, "the last time must be in [0, 86400] s");
  config.device = "scripted";
  config.trajectory_csv.clear();
  config.waypoints = std::move(waypoints);
  runtime::TeleopStack stack(config);
  if (!out.empty()) std::filesystem::create_directories(out);
  std::vector<TraceRow> trace = run_recorded(stack, ticks_for(end, config.session.rate_hz), out, progress);
  if (!out.empty()) write_trace_csv(trace, out / "trace.csv");
  return trace;
}

}  // namespace telenano::experiment
