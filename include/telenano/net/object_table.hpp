// The objects of a slave station as DDS carries them (rt/<ns>/slave/objects,
// one keyed instance per object): a scene into its messages on the station's
// side, and on a receiver's side the table the messages build up again.
// Setup and network threads only (allocates), never the haptic tick.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "telenano/net/messages.hpp"
#include "telenano/objects/scene.hpp"

namespace telenano::net {

// One message per object of `scene`, present, at rest, version 1: the
// spheres with ids 0 .. n - 1, then the rods.
std::vector<ObjectStateMessage> object_states(const objects::Scene& scene, std::uint64_t session);

class ObjectTable {
 public:
  // One received state: a new object, a change, or a removal (present
  // false). A state of another session than the table's starts the table
  // over (the station was restarted). A malformed state (a non-finite point,
  // a radius not > 0, an unknown kind) is counted and changes nothing.
  // Returns whether the table changed.
  bool apply(const ObjectStateMessage& m);

  // The present objects as a scene, in id order (spheres, then rods).
  objects::Scene scene() const;
  std::size_t size() const noexcept { return objects_.size(); }
  std::uint64_t session() const noexcept { return session_; }
  // States applied and refused so far.
  std::uint64_t changes() const noexcept { return changes_; }
  std::uint64_t malformed() const noexcept { return malformed_; }
  // The present objects' states by id.
  const std::map<std::uint32_t, ObjectStateMessage>& states() const noexcept { return objects_; }

 private:
  std::map<std::uint32_t, ObjectStateMessage> objects_;
  std::uint64_t session_ = 0;
  std::uint64_t changes_ = 0;
  std::uint64_t malformed_ = 0;
};

}  // namespace telenano::net
