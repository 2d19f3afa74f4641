// `telenano bench render [--json]`: frames per second of the 3-D view while
// the surface deforms under the tip (viewer/render_bench.hpp: a deformer
// update and its patch upload every frame, the ball, cone, lines and overlay
// text drawn), headless on the machine's OpenGL (llvmpipe here), on 200^2,
// 1024^2 and 4096^2 scans with the LOD grid, and on the 1024^2 scan with the
// one-triangle-pair-per-pixel mesh as the same-run baseline; and the median
// time of one patch upload (two dirty rectangles, every mip level, finished)
// on the 4096^2 scan. Goals: >= 60 FPS at 200^2, >= 30 FPS at 1024^2 and
// 4096^2, upload <= 0.5 ms.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "parse_values.hpp"
#include "telenano/viewer/headless_context.hpp"
#include "telenano/viewer/lod.hpp"
#include "telenano/viewer/render_bench.hpp"

namespace telenano::app {
namespace {

struct BenchOptions {
  bool json = false;
  std::string size = "1024x768";
  int frames = 60;
};

void run_bench_render(const BenchOptions& o) {
  const auto [w, h] = parse_numbers<2>("--size", o.size, 'x', "must be WxH in pixels, e.g. 1024x768");
  if (!(w >= 16 && h >= 16 && w <= 8192 && h <= 8192 && w == static_cast<int>(w) && h == static_cast<int>(h)))
    throw InvalidParameter("--size", o.size, "must be whole pixels in [16, 8192]");
  if (o.frames < 1 || o.frames > 100000) throw InvalidParameter("--frames", o.frames, "must be in [1, 100000]");
  viewer::HeadlessContext context;
  const int width = static_cast<int>(w), height = static_cast<int>(h);
  const viewer::RenderBenchFigures f = viewer::bench_render(width, height, o.frames);
  if (o.json) {
    print_json({{"fps_200", f.fps_200},
                {"fps_1024", f.fps_1024},
                {"fps_4096", f.fps_4096},
                {"fps_1024_full_mesh", f.fps_1024_full_mesh},
                {"patch_upload_ms", f.patch_upload_ms}});
    return;
  }
  std::cout << fmt::format(
      "3-D view, {} x {} px, {}^2-cell grid at most, deforming every frame, on {}\n"
      "(goals: 60 FPS at 200^2, 30 FPS at 1024^2 and 4096^2, upload <= 0.5 ms):\n"
      "  200 x 200     LOD grid   {:7.1f} FPS\n"
      "  1024 x 1024   LOD grid   {:7.1f} FPS\n"
      "  4096 x 4096   LOD grid   {:7.1f} FPS\n"
      "  1024 x 1024   full mesh  {:7.1f} FPS (baseline; the grid is {:.1f}x faster)\n"
      "patch upload (4096 x 4096, every mip level): {:.3f} ms\n",
      width, height, viewer::kDefaultMaxCells, context.renderer(), f.fps_200, f.fps_1024, f.fps_4096,
      f.fps_1024_full_mesh, f.fps_1024 / f.fps_1024_full_mesh, f.patch_upload_ms);
}

const RegisterBench kBenchRender("render", [](CLI::App& parent) {
  auto o = std::make_shared<BenchOptions>();
  auto* cmd = parent.add_subcommand(
      "render", "3-D view FPS with live deformation on 200/1024/4096 px scans vs the full mesh, patch upload time");
  cmd->add_flag("--json", o->json, "Print JSON {fps_200, fps_1024, fps_4096, fps_1024_full_mesh, patch_upload_ms}");
  cmd->add_option("--size", o->size, "Frame size WxH [px] (default 1024x768)");
  cmd->add_option("--frames", o->frames, "Frames timed per case (default 60)");
  cmd->callback([o] { run_bench_render(*o); });
});

}  // namespace
}  // namespace telenano::app
