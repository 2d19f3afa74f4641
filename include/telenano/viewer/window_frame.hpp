// The window's own framebuffer (framebuffer 0 of the current context, e.g. a
// GLFW window's): what the GUI clears before each frame and reads its
// screenshot from, as OffscreenTarget is for rendering without a window. It
// keeps GL calls out of the GUI's code. Graphics thread.
#pragma once

#include <array>

#include "telenano/viewer/image.hpp"

namespace telenano::viewer {

// Binds the window's framebuffer, sets the viewport to its fb_width x
// fb_height [px] and clears colour (to `background`, components in [0, 1])
// and depth.
void clear_window(int fb_width, int fb_height, const std::array<float, 3>& background);

// Sets the viewport to the whole window again (the renderer sets its own).
void window_viewport(int fb_width, int fb_height);

// The back buffer's pixels after drawing, top row first.
RgbaImage read_window(int fb_width, int fb_height);

}  // namespace telenano::viewer
