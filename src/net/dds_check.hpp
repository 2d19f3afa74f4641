// Turns a Cyclone DDS return code into telenano's exception family at setup.
#pragma once

#include <dds/dds.h>
#include <fmt/format.h>

#include "telenano/core/error.hpp"

namespace telenano::net {

// Returns `rc` when it is not an error; throws Error naming the call and
// DDS's reason otherwise. Setup only.
inline dds_entity_t dds_check(dds_return_t rc, const char* call) {
  if (rc < 0) throw Error(fmt::format("dds: {} failed: {}", call, dds_strretcode(rc)));
  return rc;
}

}  // namespace telenano::net
