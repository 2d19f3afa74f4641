// Timed frames of the 3-D view while the surface deforms under the tip, the
// timed code behind render_bench.hpp (`telenano bench render`, the
// loop-times experiment's "3-D graphics" row). Each frame moves the dent (a
// SurfaceDeformer update), uploads its two dirty rectangles, draws the
// surface, the ball, the cone and the lines and the overlay text, and waits
// for the GPU to finish. Needs a current GL context (HeadlessContext);
// setup-time code (allocates the scan, may throw). Private to the viewer
// (its tests include it).
#pragma once

#include <cstddef>
#include <vector>

#include "telenano/viewer/renderer.hpp"

namespace telenano::viewer {

struct FrameBenchParams {
  std::size_t scan_pixels = 200;  // the scan is scan_pixels^2 at 1 nm pitch, in [16, 8192] [px]
  SurfaceMesh mesh = SurfaceMesh::kLodGrid;
  int width = 1024, height = 768;  // frame [px]
  std::size_t frames = 60;         // frames timed, >= 1
  std::size_t warmup = 5;          // frames drawn first and not timed
};

struct FrameTimes {
  std::vector<double> frame;   // whole frame, from the deformer update to the finished drawing [s]
  std::vector<double> upload;  // the patch upload of that frame, finished [s]
};

// Throws InvalidParameter naming "scan_pixels", "frames", "width", "height".
FrameTimes time_deforming_frames(const FrameBenchParams& params);

}  // namespace telenano::viewer
