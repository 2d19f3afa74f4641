#include "frame_bench.hpp"

#include <chrono>
#include <cmath>

#include "telenano/core/error.hpp"
#include "telenano/deformation/surface_deformer.hpp"
#include "telenano/viewer/offscreen_target.hpp"
#include "telenano/viewer/overlay.hpp"
#include "telenano/viewer/overlay_context.hpp"

namespace telenano::viewer {
namespace {

constexpr double kPitch = 1e-9;           // [m]: the deform bench's pixels, so the dent is as wide in pixels
constexpr double kContactRadius = 10e-9;  // a [m]
constexpr double kDepth = 3e-9;           // d0 [m]
constexpr double kPi = 3.14159265358979323846;

// Bumps and a slow tilt a few nm high: relief at every scale, cheap to make at 4096^2.
surface::HeightMap bench_scan(std::size_t n) {
  const double side = static_cast<double>(n) * kPitch;
  surface::HeightMap m = surface::make_height_map(n, n, side, side);
  const double k = 2.0 * kPi / 80.0;  // 80 px period
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c)
      m.set(r, c,
            2e-9 * std::sin(k * static_cast<double>(c)) * std::cos(0.7 * k * static_cast<double>(r)) +
                0.5e-9 * std::sin(0.05 * k * static_cast<double>(c + r)));
  return m;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

FrameTimes time_deforming_frames(const FrameBenchParams& p) {
  if (p.scan_pixels < 16 || p.scan_pixels > 8192)
    throw InvalidParameter("scan_pixels", static_cast<double>(p.scan_pixels), "must be in [16, 8192] px");
  if (p.frames < 1) throw InvalidParameter("frames", 0.0, "must be >= 1");
  OffscreenTarget target(p.width, p.height, 0);
  RendererOptions ro;
  ro.mesh = p.mesh;
  Renderer renderer(ro);
  deformation::SurfaceDeformer deformer(bench_scan(p.scan_pixels), {});
  renderer.set_surface(deformer.scan());
  OverlayContext overlay;
  Scene scene;
  const double centre = 0.5 * static_cast<double>(p.scan_pixels) * kPitch;
  FrameTimes out;
  out.frame.reserve(p.frames);
  out.upload.reserve(p.frames);
  for (std::size_t i = 0; i < p.warmup + p.frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    // The tip circles the centre, pressing: every frame moves the dent.
    const double t = 0.05 * static_cast<double>(i);
    const double x = centre * (1.0 + 0.1 * std::cos(t)), y = centre * (1.0 + 0.1 * std::sin(t));
    const deformation::DeformationUpdate u = deformer.touch({x, y, kDepth, kContactRadius});
    const auto t_up = std::chrono::steady_clock::now();
    renderer.update_patch(deformer.deformed(), u.restored);
    renderer.update_patch(deformer.deformed(), u.written);
    target.finish();
    const double up = seconds_since(t_up);
    scene.camera.orbit(0.002, 0.0);
    scene.tip.p_ST = {x, y, renderer.surface_height(x, y) + 2e-9};
    scene.tip.f_T_S = {5e-9 * std::cos(t), 5e-9 * std::sin(t), 60e-9};
    scene.tip.in_contact = true;
    target.bind();
    renderer.render(scene, p.width, p.height);
    draw_overlay(overlay.begin(p.width, p.height), renderer, scene, p.width, p.height);
    overlay.end();
    target.finish();
    if (i >= p.warmup) {
      out.frame.push_back(seconds_since(t0));
      out.upload.push_back(up);
    }
  }
  return out;
}

}  // namespace telenano::viewer
