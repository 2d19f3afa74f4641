// Timing helpers for the benchmarks each module carries (`telenano bench
// ...`): medians of repeated batches, so that one preemption on a shared
// machine does not decide a figure. Not real-time code.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace telenano {

// Keeps the compiler from discarding a computed value.
template <class T>
inline void do_not_optimize(const T& value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

// Percentile q in [0, 1] of `values` (nearest rank); sorts a copy.
inline double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto idx = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(idx, values.size() - 1)];
}

// Runs `body(i)` for i in [0, calls) in `batches` batches and returns the
// median time per call [ns].
template <class F>
double median_ns_per_call(F&& body, std::size_t calls, std::size_t batches = 15) {
  std::vector<double> per_call;
  per_call.reserve(batches);
  for (std::size_t b = 0; b < batches; ++b) {
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < calls; ++i) body(i);
    const auto t1 = std::chrono::steady_clock::now();
    per_call.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(calls));
  }
  return percentile(std::move(per_call), 0.5);
}

// The median of `repeats` runs of `body()` [s].
template <class F>
double median_seconds(F&& body, int repeats) {
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(std::max(repeats, 0)));
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    body();
    const auto t1 = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double>(t1 - t0).count());
  }
  return percentile(std::move(t), 0.5);
}

}  // namespace telenano
