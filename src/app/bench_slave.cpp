// `telenano bench slave [--json]`: one simulated-AFM substep while the tip
// slides in contact over an atomic-step surface (slave/substep_bench.hpp),
// on a 1024^2 and a 4096^2 map. Goal: <= 1 us, so that 10 substeps fit in a
// 10 kHz tick, and no growth with the map (the closest-point search is local).
#include <iostream>

#include <fmt/format.h>

#include "bench_util.hpp"
#include "command.hpp"
#include "telenano/slave/substep_bench.hpp"

namespace telenano::app {
namespace {

// Median time of one substep [ns] over 9 batches of a line out and back.
double substep_ns(std::size_t map_pixels) {
  slave::SlidingSubstepBench bench(map_pixels);
  return median_ns_per_call([&](std::size_t i) { do_not_optimize(bench.substep(i)); },
                            2 * slave::SlidingSubstepBench::kLineSubsteps, 9);
}

void run_slave_bench(bool json) {
  const double ns1 = substep_ns(1024);
  const double ns4 = substep_ns(4096);
  if (json) {
    print_json({{"step_ns", ns1}, {"step_ns_4096", ns4}});
    return;
  }
  std::cout << fmt::format(
      "slave: one simulated-AFM substep, tip sliding in contact over steps (goal <= 1000 ns)\n"
      "  step_ns      {:8.1f} ns  (1024^2 map)\n"
      "  step_ns_4096 {:8.1f} ns  (4096^2 map: must not grow with the map)\n",
      ns1, ns4);
}

const RegisterBench kSlave("slave", "Simulated AFM substep on 1024^2 and 4096^2 maps", "step_ns, step_ns_4096",
                           run_slave_bench);

}  // namespace
}  // namespace telenano::app
