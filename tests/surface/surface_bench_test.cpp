#include "telenano/surface/surface_bench.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace telenano::surface {
namespace {

// How fast is the benchmark's business (`telenano bench surface`); here: on
// a small map it writes, reads and samples, and measures each figure. The
// .gsf holds the map's float32 samples after its header; the .gwy doubles.
TEST(SurfaceBench, MeasuresEachFigureOnASmallMap) {
  const SurfaceBenchFigures f = bench_surface_io(64);
  EXPECT_GT(f.gsf_bytes, 64.0 * 64.0 * 4.0);
  EXPECT_GT(f.gwy_bytes, 64.0 * 64.0 * 8.0);
  for (const double t : {f.t_gsf, f.t_reuse, f.t_gwy, f.t_memcpy, f.t_gsf_fresh, f.t_memcpy_fresh,
                         f.sample_bilinear_ns, f.sample_bilinear_cold_ns}) {
    EXPECT_TRUE(std::isfinite(t));
    EXPECT_GT(t, 0.0);
  }
}

}  // namespace
}  // namespace telenano::surface
