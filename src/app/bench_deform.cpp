// `telenano bench deform [--json]`: one elastic deformation update (restore
// the last patch, write the new one) on 200, 1024 and 4096 px scans of the
// same 1 nm pitch, against a full-grid recompute of the 1024 px scan in the
// same run. Goal: every update <= 50 us, whatever the scan size.
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "telenano/deformation/deform_bench.hpp"

namespace telenano::app {
namespace {

void run_bench_deform(bool json) {
  const deformation::DeformBenchFigures f = deformation::bench_deformation();
  const double u200 = f.update_us_200, u1024 = f.update_us_1024, u4096 = f.update_us_4096;
  const double full = f.full_recompute_us_1024;
  if (!json) {
    std::cout << fmt::format(
        "elastic update, a = 10 nm, 1 nm pixels (goal <= 50 us each):\n"
        "  200 x 200    {:8.2f} us\n  1024 x 1024  {:8.2f} us\n  4096 x 4096  {:8.2f} us\n"
        "full-grid recompute 1024 x 1024: {:.0f} us ({:.0f}x the update)\n",
        u200, u1024, u4096, full, full / u1024);
    return;
  }
  print_json({{"update_us_200", u200},
              {"update_us_1024", u1024},
              {"update_us_4096", u4096},
              {"full_recompute_us_1024", full}});
}

const RegisterBench kBenchDeform("deform",
                                 "Fuzzy deformation update on 200/1024/4096 px scans vs a full-grid recompute",
                                 "update_us_200, update_us_1024, update_us_4096, full_recompute_us_1024",
                                 run_bench_deform);

}  // namespace
}  // namespace telenano::app
