#include "telenano/slave/slave.hpp"

namespace telenano::slave {

const char* to_string(SlaveFault fault) noexcept {
  switch (fault) {
    case SlaveFault::kNone: return "none";
    case SlaveFault::kProbeBroken: return "probe broken";
  }
  return "unknown";
}

}  // namespace telenano::slave
