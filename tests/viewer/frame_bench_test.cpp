#include "frame_bench.hpp"

#include <gtest/gtest.h>

#include "gl_context.hpp"
#include "telenano/core/error.hpp"

namespace telenano::viewer {
namespace {

TEST(FrameBench, TimesEveryFrameAndItsUpload) {
  TELENANO_REQUIRE_GL();
  for (SurfaceMesh mesh : {SurfaceMesh::kLodGrid, SurfaceMesh::kFullMesh}) {
    FrameBenchParams p;
    p.scan_pixels = 64;
    p.mesh = mesh;
    p.width = 128;
    p.height = 96;
    p.frames = 4;
    p.warmup = 1;
    const FrameTimes t = time_deforming_frames(p);
    ASSERT_EQ(t.frame.size(), 4u);
    ASSERT_EQ(t.upload.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_GT(t.frame[i], 0.0);
      EXPECT_GT(t.upload[i], 0.0);
      EXPECT_LT(t.upload[i], t.frame[i]);  // the upload is part of its frame
    }
  }
}

TEST(FrameBench, RejectsBadParameters) {
  FrameBenchParams p;
  p.scan_pixels = 8;
  EXPECT_THROW(time_deforming_frames(p), InvalidParameter);
  p = FrameBenchParams{};
  p.frames = 0;
  EXPECT_THROW(time_deforming_frames(p), InvalidParameter);
}

}  // namespace
}  // namespace telenano::viewer
