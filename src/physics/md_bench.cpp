#include "telenano/physics/md_bench.hpp"

#include <cstddef>
#include <vector>

#include "telenano/core/bench_timing.hpp"
#include "telenano/physics/contact_hertz_dmt_jkr.hpp"
#include "telenano/physics/maugis_dugdale.hpp"

namespace telenano::physics {

MdBenchFigures bench_md_force() {
  const MaugisDugdale md(0.358);
  constexpr std::size_t n = 4096;
  std::vector<double> delta(n);
  const double lo = md.points().delta_off - 0.2, hi = 20.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    const double tri = t < 0.5 ? 2.0 * t : 2.0 - 2.0 * t;  // down and back up
    delta[i] = hi - (hi - lo) * (1.0 - tri);
  }
  MdContactState s1, s2;
  const double h0 = md.h0_bar();
  const std::size_t calls = 20 * n;
  MdBenchFigures f;
  f.md_exact_ns = median_ns_per_call([&](std::size_t i) { do_not_optimize(md.force(delta[i % n], s1).P); }, calls);
  f.md_newton_ns =
      median_ns_per_call([&](std::size_t i) { do_not_optimize(md.force_newton(delta[i % n], s2).P); }, calls / 8);
  f.dmt_ns = median_ns_per_call([&](std::size_t i) { do_not_optimize(dmt_force_bar(delta[i % n], h0)); }, calls);
  return f;
}

}  // namespace telenano::physics
