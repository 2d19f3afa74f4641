// What `telenano bench slave` times: one simulated-AFM substep (stage servo,
// piezo dynamics, tip-surface equilibrium with the MD state, bridge and ADC,
// protection) after another while the tip slides in contact over atomic
// steps (src/slave/bench_scene.hpp), where the closest-point search meets
// flat terraces and curved edges. The command keeps the clock and the figures.
#pragma once

#include <cstddef>
#include <cstdint>

#include "telenano/control/teleop_types.hpp"
#include "telenano/core/math.hpp"
#include "telenano/slave/simulated_afm.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::slave {

class SlidingSubstepBench {
 public:
  // Setup (allocates the map_pixels^2 map, may throw): a slave taking one
  // substep of 10 us per step, pressed about 2 nm into the steps at
  // (0.2, 1) um.
  explicit SlidingSubstepBench(std::size_t map_pixels);

  // Substep i of the scan: 1 um along x in kLineSubsteps substeps (2 um/s),
  // then back, again from i = 2 kLineSubsteps. Returns the step's status
  // flags. Real-time safe.
  std::uint32_t substep(std::size_t i) noexcept;

  static constexpr std::size_t kLineSubsteps = 50000;  // substeps of one 1 um line [-]
  static constexpr double kSubstep = 1e-5;             // [s]

  const SimulatedAfm& afm() const noexcept { return afm_; }

 private:
  surface::HeightMap map_;  // before afm_, which keeps a pointer to it
  SimulatedAfm afm_;
  control::StageCommand cmd_;
  Vec3 start_ = Vec3::Zero();  // the scan's start [m]
};

}  // namespace telenano::slave
