#include "telenano/physics/md_bench.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace telenano::physics {
namespace {

// How fast is the benchmark's business (`telenano bench physics`); here: it
// measures each of its three figures.
TEST(MdBench, MeasuresEachFigure) {
  const MdBenchFigures f = bench_md_force();
  for (const double ns : {f.md_exact_ns, f.md_newton_ns, f.dmt_ns}) {
    EXPECT_TRUE(std::isfinite(ns));
    EXPECT_GT(ns, 0.0);
  }
}

}  // namespace
}  // namespace telenano::physics
