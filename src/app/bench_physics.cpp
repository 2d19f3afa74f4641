// `telenano bench physics [--json]`: the exact Maugis-Dugdale force per call
// (fast path), a plain safeguarded-Newton solve of the same equations and DMT
// for scale, measured in the same run on the same separations.
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "telenano/physics/md_bench.hpp"

namespace telenano::app {
namespace {

void run_physics_bench(bool json) {
  const physics::MdBenchFigures f = physics::bench_md_force();
  const double fast = f.md_exact_ns, newton = f.md_newton_ns, dmt = f.dmt_ns;
  if (json) {
    print_json({{"md_exact_ns", fast}, {"md_newton_ns", newton}, {"dmt_ns", dmt}});
    return;
  }
  std::cout << fmt::format(
      "physics: exact Maugis-Dugdale force per call (lambda 0.358, approach-retract sweep)\n"
      "  md_exact_ns  {:8.1f} ns  (table guess + one Newton correction; paper: 6000 ns, goal <= 100 ns)\n"
      "  md_newton_ns {:8.1f} ns  (safeguarded Newton from the bracket middle)\n"
      "  dmt_ns       {:8.1f} ns  (closed-form DMT, for scale)\n",
      fast, newton, dmt);
}

const RegisterBench kPhysics("physics", "Maugis-Dugdale force per call: fast exact vs Newton vs DMT",
                             "md_exact_ns, md_newton_ns, dmt_ns", run_physics_bench);

}  // namespace
}  // namespace telenano::app
