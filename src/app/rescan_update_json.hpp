// What a rescan changed in a picture (imaging::RescanUpdate) as the rescans'
// JSON lists it, for `run` and `master` alike.
#pragma once

#include <nlohmann/json.hpp>

#include "telenano/imaging/picture.hpp"

namespace telenano::app {

inline nlohmann::json rescan_update_json(const imaging::RescanUpdate& u) {
  return {{"detected", u.detected},           {"moved", u.moved},
          {"appeared", u.appeared},           {"vanished", u.vanished},
          {"largest_move_m", u.largest_move}, {"untracked_px", u.untracked},
          {"rods_found", u.rods_found},       {"rods_moved", u.rods_moved},
          {"rods_vanished", u.rods_vanished}};
}

}  // namespace telenano::app
