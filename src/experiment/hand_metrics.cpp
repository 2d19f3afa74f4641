#include "telenano/experiment/hand_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace telenano::experiment {

double rms_step(std::span<const Vec3> f) {
  if (f.size() < 2) return 0.0;
  double sum = 0.0;
  for (std::size_t k = 1; k < f.size(); ++k) sum += (f[k] - f[k - 1]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(f.size() - 1));
}

double peak_norm(std::span<const Vec3> f) {
  double peak = 0.0;
  for (const Vec3& v : f) peak = std::max(peak, v.norm());
  return peak;
}

double rms_norm(std::span<const Vec3> f) {
  if (f.empty()) return 0.0;
  double sum = 0.0;
  for (const Vec3& v : f) sum += v.squaredNorm();
  return std::sqrt(sum / static_cast<double>(f.size()));
}

HandMetrics hand_metrics(const std::vector<TraceRow>& trace) {
  std::vector<Vec3> hand;
  hand.reserve(trace.size());
  for (const TraceRow& row : trace) hand.push_back(row.f_DM);
  const auto first_contact = std::find_if(trace.begin(), trace.end(), [](const TraceRow& r) { return r.contact; });
  HandMetrics m;
  m.jitter_N = rms_step(hand);
  m.peak_N = peak_norm(hand);
  m.jitter_fraction = m.peak_N > 0.0 ? m.jitter_N / m.peak_N : 0.0;
  m.free_ticks = static_cast<std::size_t>(first_contact - trace.begin());
  m.free_rms_N = rms_norm(std::span<const Vec3>(hand.data(), m.free_ticks));
  return m;
}

}  // namespace telenano::experiment
