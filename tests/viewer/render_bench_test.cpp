// The render benchmark's figures and the graphics row's frame times.
#include "telenano/viewer/render_bench.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "gl_context.hpp"
#include "telenano/core/error.hpp"

namespace telenano::viewer {
namespace {

TEST(RenderBench, TimesTheGraphicsRowsFrames) {
  TELENANO_REQUIRE_GL();
  const std::vector<double> t = time_graphics_frames(3);
  ASSERT_EQ(t.size(), 3u);
  for (double s : t) EXPECT_GT(s, 0.0);
  EXPECT_THROW(time_graphics_frames(0), InvalidParameter);
}

TEST(RenderBench, GivesEveryFigure) {
  TELENANO_REQUIRE_GL();
  const RenderBenchFigures f = bench_render(64, 48, 1);
  for (double v : {f.fps_200, f.fps_1024, f.fps_4096, f.fps_1024_full_mesh, f.patch_upload_ms}) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GT(v, 0.0);
  }
  EXPECT_THROW(bench_render(64, 48, 0), InvalidParameter);
}

}  // namespace
}  // namespace telenano::viewer
