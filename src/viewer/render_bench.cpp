#include "telenano/viewer/render_bench.hpp"

#include <algorithm>

#include "frame_bench.hpp"

namespace telenano::viewer {
namespace {

// The median (nearest rank) of `values`; 0 for none.
double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(0.5 * static_cast<double>(values.size() - 1) + 0.5)];
}

FrameTimes time_case(std::size_t n, SurfaceMesh mesh, int width, int height, int frames) {
  FrameBenchParams p;
  p.scan_pixels = n;
  p.mesh = mesh;
  p.width = width;
  p.height = height;
  p.frames = static_cast<std::size_t>(std::max(frames, 0));
  return time_deforming_frames(p);
}

double fps(const FrameTimes& t) { return 1.0 / median(t.frame); }

}  // namespace

RenderBenchFigures bench_render(int width, int height, int frames) {
  RenderBenchFigures f;
  f.fps_200 = fps(time_case(200, SurfaceMesh::kLodGrid, width, height, frames));
  f.fps_1024 = fps(time_case(1024, SurfaceMesh::kLodGrid, width, height, frames));
  const FrameTimes t4096 = time_case(4096, SurfaceMesh::kLodGrid, width, height, frames);
  f.fps_4096 = fps(t4096);
  f.patch_upload_ms = 1e3 * median(t4096.upload);
  // The baseline runs at a few FPS: fewer frames give the same median.
  f.fps_1024_full_mesh = fps(time_case(1024, SurfaceMesh::kFullMesh, width, height, std::max(3, frames / 6)));
  return f;
}

std::vector<double> time_graphics_frames(std::size_t frames) {
  FrameBenchParams p;
  p.scan_pixels = 200;
  p.frames = frames;
  return time_deforming_frames(p).frame;
}

}  // namespace telenano::viewer
