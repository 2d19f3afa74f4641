#include "telenano/slave/substep_bench.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"

namespace telenano::slave {
namespace {

// The timed scene is what it claims: the tip pressed into contact, sliding
// along x with the command, in contact all the way, with no fault and no
// allocation.
TEST(SlidingSubstepBench, SlidesInContactWithoutAllocating) {
  SlidingSubstepBench bench(256);
  const SimulatedAfm& afm = bench.afm();
  ASSERT_TRUE(afm.truth().tip->md.attached);
  EXPECT_GT(afm.truth().tip->normal_force, 0.0);  // pressed in: repulsive
  const double x0 = afm.reading().p_ST.x();
  const int substeps = 5000;  // 0.1 um at 2 um/s
  ASSERT_TRUE(alloc_hook_installed());
  AllocationGuard guard;
  std::uint32_t any = 0;
  for (int i = 0; i < substeps; ++i) {
    const std::uint32_t flags = bench.substep(static_cast<std::size_t>(i));
    any |= flags;
    ASSERT_TRUE(flags & status_flags::kContact) << i;
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_FALSE(any & status_flags::kProbeBroken);
  EXPECT_EQ(afm.status().fault, SlaveFault::kNone);
  // The stage follows the ramp a few nm behind (the command has no rate).
  const double commanded = 1e-6 * substeps / SlidingSubstepBench::kLineSubsteps;
  const double moved = afm.reading().p_ST.x() - x0;
  EXPECT_NEAR(moved, commanded, 0.1 * commanded);
}

}  // namespace
}  // namespace telenano::slave
