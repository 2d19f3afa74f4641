// A frame of a pushing experiment: the scan from above (2-D), the objects
// as they lie (the first, the pushed one, highlighted), the tip and its
// force, the pushed object's path so far, zoomed on the push. Private to the module.
#pragma once

#include <filesystem>
#include <vector>

#include "telenano/core/math.hpp"
#include "telenano/experiment/config.hpp"
#include "telenano/objects/object_world.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::experiment {

// Renders and writes `png`. Throws Error (no headless GL), FileError.
void write_push_frame(const runtime::TeleopStack& stack, const objects::ObjectWorld& world, const Vec3& tip_S,
                      const Vec3& force_S, const Vec3& view_centre_S, const std::vector<Vec3>& path,
                      const RenderParams& size, const std::filesystem::path& png);

}  // namespace telenano::experiment
