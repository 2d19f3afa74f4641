// `telenano bench push [--json]`: one simulated-AFM substep while the tip
// pushes a 25 nm gold sphere (slave/object_push_bench.hpp) among 0, 100
// and 10,000 other spheres spread over the scan ("0": the pushed sphere
// alone). Goal: step_ns_10000 <= 2 x step_ns_0 in the same run (the grid
// keeps the object query local).
#include <iostream>

#include <fmt/format.h>

#include "bench_util.hpp"
#include "command.hpp"
#include "telenano/slave/object_push_bench.hpp"

namespace telenano::app {
namespace {

// Median time of one substep [ns] over 9 batches of 50,000 substeps (0.1 um
// of push each, 0.9 um in all).
double push_substep_ns(std::size_t others) {
  slave::ObjectPushBench bench(others);
  return median_ns_per_call([&](std::size_t) { do_not_optimize(bench.substep()); }, 50000, 9);
}

void run_push_bench(bool json) {
  const double ns0 = push_substep_ns(0);
  const double ns100 = push_substep_ns(100);
  const double ns10000 = push_substep_ns(10000);
  if (json) {
    print_json({{"step_ns_0", ns0}, {"step_ns_100", ns100}, {"step_ns_10000", ns10000}});
    return;
  }
  std::cout << fmt::format(
      "push: one simulated-AFM substep, tip pushing a 25 nm sphere (goal: step_ns_10000 <= 2 x step_ns_0)\n"
      "  step_ns_0     {:8.1f} ns  (the pushed sphere alone)\n"
      "  step_ns_100   {:8.1f} ns  (100 other spheres on the scan)\n"
      "  step_ns_10000 {:8.1f} ns  (10,000 other spheres)\n",
      ns0, ns100, ns10000);
}

const RegisterBench kPush("push", "Simulated AFM substep pushing a sphere among 0, 100, 10,000 objects",
                          "step_ns_0, step_ns_100, step_ns_10000", run_push_bench);

}  // namespace
}  // namespace telenano::app
