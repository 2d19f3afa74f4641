// What `telenano bench push` times: one simulated-AFM substep while the tip
// pushes a 25 nm gold sphere along x on a flat silicon scan of 4 um x 4 um,
// among `others` 10 nm gold spheres spread over the scan (a jittered
// lattice, none within 200 nm of the pushed sphere's lane). "0" is the
// pushed sphere alone. The tip's apex rides 2 nm above the substrate (free
// of it): the substep's cost beyond the surface's is the tip-object MD
// contact, the grid query and the push. The command keeps the clock.
#pragma once

#include <cstddef>
#include <cstdint>

#include "telenano/control/teleop_types.hpp"
#include "telenano/objects/object_world.hpp"
#include "telenano/slave/simulated_afm.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::slave {

class ObjectPushBench {
 public:
  // Setup (allocates, may throw): the scene, the slave with the objects
  // attached, taking one substep of 10 us per step, and the tip brought
  // against the sphere until it moves.
  explicit ObjectPushBench(std::size_t others);

  // The next substep: the tip advances 2 pm along x (0.2 um/s), pushing the
  // sphere. Returns the step's status flags. Real-time safe; good for
  // kMaxSubsteps calls in all.
  std::uint32_t substep() noexcept;

  static constexpr double kSubstep = 1e-5;                // [s]
  static constexpr double kAdvance = 2e-12;               // tip travel per substep [m]
  static constexpr std::size_t kMaxSubsteps = 1'000'000;  // 2 um of the 3 um lane
  static constexpr double kPushedRadius = 25e-9;          // [m]

  const SimulatedAfm& afm() const noexcept { return afm_; }
  const objects::ObjectWorld& world() const noexcept { return world_; }
  // The pushed sphere's index in world().
  std::uint32_t pushed() const noexcept { return 0; }

 private:
  surface::HeightMap map_;      // before world_ and afm_, which keep pointers to it
  objects::ObjectWorld world_;  // before afm_, which keeps a pointer to it
  SimulatedAfm afm_;
  control::StageCommand cmd_;
};

}  // namespace telenano::slave
