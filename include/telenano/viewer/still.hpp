// One frame of a scene rendered without a display (EGL surfaceless context,
// offscreen framebuffer, overlay text through ImGui): what `telenano render`
// writes as PNG. Setup-time code: allocates, throws.
#pragma once

#include "telenano/surface/height_map.hpp"
#include "telenano/viewer/image.hpp"
#include "telenano/viewer/renderer.hpp"
#include "telenano/viewer/scene.hpp"

namespace telenano::viewer {

struct StillOptions {
  int width = 1024;     // [px], in [16, 8192]
  int height = 768;     // [px], in [16, 8192]
  int samples = 4;      // multisampling, 0 or 2..8
  bool overlay = true;  // axes, bars and readout text
  RendererOptions renderer;
};

// Renders `scene` over `map`. Throws InvalidParameter for a map the viewer
// cannot show (check_displayable) or a bad size, Error when no headless GL
// context can be created (the message says which EGL step failed).
RgbaImage render_still(const surface::HeightMap& map, const Scene& scene, const StillOptions& options = {});

}  // namespace telenano::viewer
