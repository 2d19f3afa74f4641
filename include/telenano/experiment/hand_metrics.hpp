// What the operator's hand feels over a recorded run, from the force sent to
// the device f_DM tick by tick (TraceRow::f_DM, trace.csv hand_f*): how rough
// the force path is (the tick-to-tick change), its peak, and how much force
// reaches the hand while the tip is still free. These are the figures a
// smoother force path (filtering, rate limiting) is judged against.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "telenano/core/math.hpp"
#include "telenano/experiment/trace.hpp"

namespace telenano::experiment {

struct HandMetrics {
  double jitter_N = 0.0;         // sqrt(mean_k |f(k) - f(k-1)|^2) over the run [N]
  double peak_N = 0.0;           // max_k |f(k)| [N]
  double jitter_fraction = 0.0;  // jitter_N / peak_N [-]; 0 when the peak is 0
  double free_rms_N = 0.0;       // sqrt(mean |f(k)|^2) over the ticks before the first contact [N]; 0 when none
  std::size_t free_ticks = 0;    // how many ticks free_rms_N was taken over
};

// RMS of the tick-to-tick change of a force series [N]: the n - 1 differences
// of n samples; 0 for fewer than 2 samples.
double rms_step(std::span<const Vec3> f);
// Largest |f(k)| [N]; 0 for none.
double peak_norm(std::span<const Vec3> f);
// RMS of |f(k)| [N]; 0 for none.
double rms_norm(std::span<const Vec3> f);

// The metrics of the hand force over `trace`. First contact: the first row
// whose sensed contact flag (TraceRow::contact, the slave's in_contact) is set;
// a run that never touches is free throughout.
HandMetrics hand_metrics(const std::vector<TraceRow>& trace);

}  // namespace telenano::experiment
