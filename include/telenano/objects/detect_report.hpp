// The particles a detection found as the key-value document that
// `telenano objects detect --json` prints and the Python API's
// telenano.detect_objects returns: both call this, so their keys cannot drift
// apart. Setup-time (allocates); not real-time safe.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "telenano/objects/detect.hpp"

namespace telenano::objects {

// {"count", "objects": [{"id" (1-based), "type" ("sphere"), "x", "y" (apex in S [m]),
// "radius", "height", "base_z", "width" [m]}]}.
nlohmann::json detection_report(const Detection& detection);

}  // namespace telenano::objects
