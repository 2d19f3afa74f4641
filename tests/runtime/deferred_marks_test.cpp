#include "telenano/runtime/deferred_marks.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/synthetic.hpp"

namespace telenano::runtime {
namespace {

// 128 x 128 px over 512 nm (4 nm pixels), rough, so "unchanged" cannot pass on zeros.
surface::HeightMap scan() {
  return surface::make_synthetic("rough", {{"xres", "128"}, {"yres", "128"}, {"xreal", "512e-9"}, {"yreal", "512e-9"}});
}

deformation::SurfaceDeformer plastic() {
  deformation::DeformerParams p;
  p.recovery = deformation::Recovery::kPlastic;
  return deformation::SurfaceDeformer(scan(), p);
}

bool unchanged(const deformation::SurfaceDeformer& d) {
  for (std::size_t i = 0; i < d.scan().data.size(); ++i)
    if (d.scan().data[i] != d.deformed().data[i]) return false;
  return true;
}

// scan - deformed at the pixel holding (x, y) [m].
double dent_at(const deformation::SurfaceDeformer& d, double x, double y) {
  const surface::HeightMap& m = d.scan();
  const auto col = static_cast<std::size_t>(x / m.dx());
  const auto row = m.yres - 1 - static_cast<std::size_t>(y / m.dy());
  return m.at(row, col) - d.deformed().at(row, col);
}

TEST(DeferredMarks, RefusesAnElasticDeformerAndAnEmptyQueue) {
  deformation::SurfaceDeformer elastic(scan(), {});
  try {
    DeferredMarks m(elastic);
    FAIL() << "an elastic deformer was taken";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "deformer");
  }
  deformation::SurfaceDeformer d = plastic();
  try {
    DeferredMarks m(d, 0);
    FAIL() << "an empty queue was taken";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "capacity");
  }
}

// Pressing at one place: nothing reaches the surface during the contact; after
// it, one mark as deep as the deepest indentation.
TEST(DeferredMarks, AContactsDentReachesTheSurfaceOnlyAfterItAndOnceAtItsDeepest) {
  deformation::SurfaceDeformer d = plastic();
  DeferredMarks m(d);
  const surface::HeightMap& map = d.scan();
  const double x = map.x_of_col(64), y = map.y_of_row(64);  // a pixel's centre
  for (int i = 1; i <= 50; ++i) m.contact({x + 0.1e-9 * (i % 3), y, 0.04e-9 * i, 5e-9});  // deepening to 2 nm
  for (int i = 0; i < 10; ++i) m.contact({x, y, 1e-9, 5e-9});                          // easing off
  EXPECT_TRUE(unchanged(d)) << "the slave would meet its own dent";
  EXPECT_EQ(m.pending(), 1u) << "within a quarter contact radius: one dent, the deepest";
  m.idle();
  EXPECT_EQ(m.pending(), 0u);
  EXPECT_EQ(m.written(), 1u);
  // The dent at the contact point is its depth d0; 0.2 nm off it, with a
  // spread of ~8 nm, exp(-(0.2/8)^2) of it.
  EXPECT_NEAR(dent_at(d, x, y), 2e-9, 0.01e-9);
}

// A scratch: the dents along it are queued, then written two a tick.
TEST(DeferredMarks, AScratchIsWrittenTwoDentsATickAfterTheTipHasLeft) {
  deformation::SurfaceDeformer d = plastic();
  DeferredMarks m(d);
  const double a = 4e-9;  // contact radius: a dent every 2 nm is beyond a/4 of the last
  const double x0 = d.scan().x_of_col(25), y = d.scan().y_of_row(64);  // pixel centres
  for (int i = 0; i < 40; ++i) m.contact({x0 + 2e-9 * i, y, 1e-9, a});
  EXPECT_EQ(m.pending(), 40u);
  EXPECT_TRUE(unchanged(d));
  for (int tick = 1; tick <= 20; ++tick) {
    m.idle();
    EXPECT_EQ(m.written(), 2u * static_cast<unsigned>(tick));
  }
  EXPECT_EQ(m.pending(), 0u);
  for (int i = 0; i < 40; i += 2) EXPECT_NEAR(dent_at(d, x0 + 2e-9 * i, y), 1e-9, 0.01e-9) << i;
  m.idle();  // nothing left: nothing changes
  EXPECT_EQ(m.written(), 40u);
}

// A full queue writes its oldest dent at once, far behind the tip.
TEST(DeferredMarks, AFullQueueWritesItsOldestDentEarly) {
  deformation::SurfaceDeformer d = plastic();
  DeferredMarks m(d, 3);
  const surface::HeightMap& map = d.scan();
  const double y = map.y_of_row(64);
  auto x = [&](int i) { return map.x_of_col(static_cast<std::size_t>(20 + 20 * i)); };  // 80 nm apart
  for (int i = 0; i < 5; ++i) m.contact({x(i), y, 1e-9, 4e-9});
  EXPECT_EQ(m.pending(), 3u);
  EXPECT_EQ(m.written_early(), 2u);
  EXPECT_NEAR(dent_at(d, x(0), y), 1e-9, 0.01e-9);
  EXPECT_NEAR(dent_at(d, x(1), y), 1e-9, 0.01e-9);
  EXPECT_EQ(dent_at(d, x(4), y), 0.0) << "still queued";
}

TEST(DeferredMarks, QueueingAndWritingAllocateNothing) {
  ASSERT_TRUE(alloc_hook_installed());
  deformation::SurfaceDeformer d = plastic();
  DeferredMarks m(d, 64);
  AllocationGuard guard;
  for (int i = 0; i < 500; ++i) {
    if (i % 100 < 70) {
      m.contact({20e-9 + 0.9e-9 * i, 254e-9, 1e-9, 3e-9});
    } else {
      m.idle();
    }
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_GT(m.written(), 0u);
  EXPECT_GT(m.written_early(), 0u);
}

}  // namespace
}  // namespace telenano::runtime
