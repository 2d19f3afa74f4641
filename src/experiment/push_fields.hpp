// The fields every pushing experiment has (push_particle, push_rod), checked
// alike. Private to the module.
#pragma once

#include <string>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::experiment {

struct PushFields {
  double radius;       // the object's [m]
  double apex_height;  // tip apex above the substrate [m]
  double gap;          // tip-object gap at the start [m]
  double push;         // commanded tip travel [m]
  double speed;        // [m/s]
  double hold;         // still before and after [s]
};

// Throws InvalidParameter naming "<section>.<field>"; `object` names what
// the apex must stay below ("the sphere", "the rod").
inline void check_push_fields(const std::string& section, const PushFields& f, const char* object) {
  require_positive(section + ".radius", f.radius);
  require_positive(section + ".apex_height", f.apex_height);
  require_positive(section + ".gap", f.gap);
  require_positive(section + ".push", f.push);
  require_positive(section + ".speed", f.speed);
  require_non_negative(section + ".hold", f.hold);
  if (!(f.apex_height < 2.0 * f.radius))
    throw InvalidParameter(section + ".apex_height", f.apex_height,
                           std::string("must be below ") + object + "'s top (2 radius)");
}

}  // namespace telenano::experiment
