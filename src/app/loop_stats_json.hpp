// The loop statistics as JSON and as the paper's Table 1 rows, for `bench
// loop`, `run` and the experiments. Durations in microseconds.
#pragma once

#include <array>

#include <nlohmann/json.hpp>

#include "telenano/runtime/loop_stats.hpp"

namespace telenano::app {

// {"p50", "p99", "max", "mean"} of one component [us].
inline nlohmann::json percentiles_us(const runtime::DurationSummary& s) {
  return {{"p50", 1e-3 * s.p50}, {"p99", 1e-3 * s.p99}, {"max", 1e-3 * s.max}, {"mean", 1e-3 * s.mean}};
}
inline nlohmann::json percentiles_us(const runtime::DurationHistogram& h) { return percentiles_us(h.summary()); }

// {"<component>": {"p50", "p99", "max", "mean", "count"}, ...} for every component with samples.
inline nlohmann::json components_us(const std::array<runtime::DurationSummary, runtime::kLoopComponents>& s) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < runtime::kLoopComponents; ++i) {
    if (s[i].count == 0) continue;
    nlohmann::json j = percentiles_us(s[i]);
    j["count"] = s[i].count;
    out[runtime::to_string(static_cast<runtime::LoopComponent>(i))] = j;
  }
  return out;
}
inline nlohmann::json components_us(const runtime::LoopStats& s) {
  std::array<runtime::DurationSummary, runtime::kLoopComponents> summaries;
  for (std::size_t i = 0; i < runtime::kLoopComponents; ++i) summaries[i] = s.histograms[i].summary();
  return components_us(summaries);
}

}  // namespace telenano::app
