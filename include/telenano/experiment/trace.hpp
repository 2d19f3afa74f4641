// What an experiment records every tick, and its CSV form (trace.csv).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "telenano/core/math.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::experiment {

struct TraceRow {
  double t = 0.0;                 // loop time [s]
  Vec3 p_DM = Vec3::Zero();       // master position in D [m]
  Vec3 p_ST = Vec3::Zero();       // sensed stage (undeflected tip) position in S [m]
  double deflection = 0.0;        // measured cantilever deflection d_theta [m]
  Vec3 f_T_S = Vec3::Zero();      // estimated tip force in S [N] (z > 0 repulsive)
  Vec3 f_DM = Vec3::Zero();       // force sent to the operator's hand in D [N]
  double gap = 0.0;               // undeflected tip-sample separation g0 along the normal (simulation truth) [m]
  double base_height = 0.0;       // undeflected tip apex above the start point's surface height (truth) [m]
  bool contact = false;           // tip attached (contact state)
  Vec3 object_S = Vec3::Zero();   // the pushed object's centre in S (push experiments; truth) [m]
  std::uint8_t object_mode = 0;   // how it moved the last time it moved (objects::PushMode)
  Vec3 f_truth_S = Vec3::Zero();  // force on the tip in S (simulation truth, push experiments) [N]
  // The tip force f_DM was scaled from: the force estimator's output, from
  // the sample before this tick's step (as f_DM), in S [N].
  Vec3 f_fed_S = Vec3::Zero();
};

// Advances the stack's session by one tick and returns the row. Not real-time (reads the truth).
TraceRow step_and_trace(runtime::TeleopStack& stack);

// The columns of trace.csv in file order (the Python API's trace keys are
// the same): t_s, master_x_m .. contact, fed_fx_N, fed_fy_N, fed_fz_N and,
// `with_object`, object_x_m, object_y_m, tip_fx_N, tip_fy_N, tip_fz_N.
const std::vector<std::string>& trace_columns(bool with_object = false);

// Row `r` as one value per trace_columns(with_object) entry (contact 0 or 1);
// `row` must hold that many. Real-time safe.
void trace_values(const TraceRow& r, bool with_object, std::span<double> row) noexcept;

// Writes the rows with a header line, full precision: t_s .. contact, then
// the fed-back force fed_fx_N, fed_fy_N, fed_fz_N; `with_object` adds
// object_x_m, object_y_m and the true tip force tip_fx_N, tip_fy_N, tip_fz_N.
// Throws FileError naming the file.
void write_trace_csv(const std::vector<TraceRow>& rows, const std::filesystem::path& path, bool with_object = false);

}  // namespace telenano::experiment
