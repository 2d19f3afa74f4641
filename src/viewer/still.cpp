#include "telenano/viewer/still.hpp"

#include <algorithm>
#include <cmath>

#include "telenano/core/error.hpp"
#include "telenano/viewer/headless_context.hpp"
#include "telenano/viewer/offscreen_target.hpp"
#include "telenano/viewer/overlay.hpp"
#include "telenano/viewer/overlay_context.hpp"

namespace telenano::viewer {

RgbaImage render_still(const surface::HeightMap& map, const Scene& scene, const StillOptions& options) {
  // Check the input before the (slower) GL start so that bad data fail fast.
  check_displayable(map, "surface");
  if (options.width < 16 || options.width > 8192)
    throw InvalidParameter("width", options.width, "must be in [16, 8192] px");
  if (options.height < 16 || options.height > 8192)
    throw InvalidParameter("height", options.height, "must be in [16, 8192] px");
  HeadlessContext context;
  OffscreenTarget target(options.width, options.height, options.samples);
  Renderer renderer(options.renderer);
  renderer.set_surface(map);
  target.bind();
  renderer.render(scene, options.width, options.height);
  if (options.overlay) {
    // The built-in font is 13 px: scale it with the image beyond 1280 px.
    OverlayContext overlay(std::max(1.0f, std::round(static_cast<float>(options.width) / 1280.0f)));
    draw_overlay(overlay.begin(options.width, options.height), renderer, scene, options.width, options.height);
    overlay.end();
  }
  return target.read();
}

}  // namespace telenano::viewer
