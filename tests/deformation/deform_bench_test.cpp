#include "telenano/deformation/deform_bench.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace telenano::deformation {
namespace {

// How fast is the benchmark's business (`telenano bench deform`); here: it
// measures each of its four figures.
TEST(DeformBench, MeasuresEachFigure) {
  const DeformBenchFigures f = bench_deformation();
  for (const double us : {f.update_us_200, f.update_us_1024, f.update_us_4096, f.full_recompute_us_1024}) {
    EXPECT_TRUE(std::isfinite(us));
    EXPECT_GT(us, 0.0);
  }
}

}  // namespace
}  // namespace telenano::deformation
