// One object's state as a session file records it (docs/recording.md): a
// record each time the object moves, changes mode, appears (a piece of a
// broken rod) or goes, so that the file holds every object's path. Plain
// data of a fixed size: the file format fixes it.
#pragma once

#include <cstdint>
#include <type_traits>

#include "telenano/objects/object_world.hpp"
#include "telenano/runtime/loop_sample.hpp"

namespace telenano::runtime {

struct ObjectRecord {
  double t = 0.0;              // loop time [s]
  std::uint64_t tick = 0;      // haptic tick index
  std::uint32_t id = 0;        // the object's number: spheres, then rods, then pieces of broken rods
  std::uint8_t kind = 0;       // 0: sphere, 1: rod
  std::uint8_t mode = 0;       // what it does now (objects::PushMode)
  std::uint8_t present = 1;    // 0: gone
  std::uint8_t joined = 0;     // 1: a rod segment joined to object id - 1 (one bending tube)
  Triple end0_S{};             // a sphere's centre, a rod's axis end 0, in S [m]
  Triple end1_S{};             // a sphere's centre, a rod's axis end 1 [m]
  double radius = 0.0;         // [m]
  double peak_strain = 0.0;    // largest bending strain so far (rods) [-]
  std::uint16_t material = 0;  // index in physics::materials()
  std::uint16_t reserved2[3] = {};
};
static_assert(std::is_trivially_copyable_v<ObjectRecord>);
static_assert(sizeof(ObjectRecord) == 96, "the session file format fixes the record size");

// Real-time: object `id`'s state at loop time t [s] of `tick`.
inline ObjectRecord make_object_record(double t, std::uint64_t tick, std::uint32_t id,
                                       const objects::ObjectState& o) noexcept {
  ObjectRecord r;
  r.t = t;
  r.tick = tick;
  r.id = id;
  r.kind = static_cast<std::uint8_t>(o.kind);
  r.mode = static_cast<std::uint8_t>(o.mode);
  r.present = 1;
  r.end0_S = to_triple(o.end0_S);
  r.end1_S = to_triple(o.end1_S);
  r.radius = o.radius;
  r.peak_strain = o.peak_strain;
  r.material = o.material;
  r.joined = o.chain_prev != objects::kNoObject ? 1 : 0;  // a chain's segments have consecutive ids
  return r;
}

}  // namespace telenano::runtime
