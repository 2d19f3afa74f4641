// The surface the slave's speed figures are measured on, shared by
// `telenano bench slave` (substep_bench.cpp) and the Google Benchmark
// program bench/slave_bench.cpp so that both time the same surface (and
// tip_interaction_test counts the cost of a substep on it): a 2 um
// square of 2 nm atomic steps every 100 nm (edges 5 nm wide), rising along
// 0.3 rad, sampled n x n. A tip sliding along x crosses a step every
// ~105 nm, so the closest-point search meets flat terraces and curved edges.
// Setup only (allocates the map).
#pragma once

#include <cstddef>

#include "telenano/surface/height_map.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::slave {

inline surface::HeightMap bench_steps_map(std::size_t n) {
  surface::StepsParams sp;
  sp.xres = sp.yres = n;
  sp.xreal = sp.yreal = 2e-6;
  sp.step_height = 2e-9;
  sp.terrace_width = 100e-9;
  sp.angle = 0.3;
  return surface::make_steps(sp);
}

}  // namespace telenano::slave
