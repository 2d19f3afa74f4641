// The 3-D view's speed while the surface deforms under the tip: the figures
// of `telenano bench render` and the loop-times experiment's "3-D graphics"
// row (the paper's Table 1: 31.5 ms). Every timed frame moves the dent,
// uploads its dirty rectangles, draws the surface, the ball, the cone, the
// lines and the overlay text and waits for the GPU. Needs a current GL 3.3
// context (HeadlessContext); setup-time code (allocates the scans, throws).
#pragma once

#include <cstddef>
#include <vector>

namespace telenano::viewer {

struct RenderBenchFigures {
  double fps_200 = 0.0;             // 200^2 scan, LOD grid: 1 / median frame time [1/s]
  double fps_1024 = 0.0;            // 1024^2, LOD grid [1/s]
  double fps_4096 = 0.0;            // 4096^2, LOD grid [1/s]
  double fps_1024_full_mesh = 0.0;  // 1024^2, one triangle pair per pixel: the same run's baseline [1/s]
  double patch_upload_ms = 0.0;     // median patch upload on the 4096^2 scan, every mip level, finished [ms]
};

// Frames of width x height [px], `frames` timed per LOD-grid case (>= 1;
// the slow baseline times a sixth of them, at least 3). Throws
// InvalidParameter naming "frames", or "width" / "height" beyond the
// driver's framebuffer size.
RenderBenchFigures bench_render(int width, int height, int frames);

// The graphics row: `frames` frames (>= 1) of a 200 x 200 scan at 1024 x 768,
// each one's time [s]. Throws InvalidParameter naming "frames".
std::vector<double> time_graphics_frames(std::size_t frames);

}  // namespace telenano::viewer
