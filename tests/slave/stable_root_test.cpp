#include "telenano/slave/stable_root.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"

namespace telenano::slave {
namespace {

// A linear spring pressing back from a: f = -k (g - a), slope -k (exact).
class Spring final : public ForceBranch {
 public:
  Spring(double k, double a) : k_(k), a_(a) {}
  ForceAt at(double g) const noexcept override { return {-k_ * (g - a_), -k_, 0.0, true}; }

 private:
  double k_, a_;
};

// An attraction f = -A / g^2, its slope 2 A / g^3 given or withheld.
class InverseSquare final : public ForceBranch {
 public:
  InverseSquare(double a, bool slope_known) : a_(a), known_(slope_known) {}
  ForceAt at(double g) const noexcept override {
    return {-a_ / (g * g), known_ ? 2.0 * a_ / (g * g * g) : 0.0, 0.0, known_};
  }

 private:
  double a_;
  bool known_;
};

// r(g) = g - f(g) = 1 / (1 - g) with c = 1, g0 = 0: positive and rising for
// g < 1, so the walk downhill (towards -inf) never meets a root.
class NoRoot final : public ForceBranch {
 public:
  ForceAt at(double g) const noexcept override {
    const double r = 1.0 / (1.0 - g);
    return {g - r, 1.0 - r * r, 0.0, true};
  }
};

double residual(const ForceBranch& f, double g, const StableRootOptions& o) {
  return g - o.g0 - o.compliance * f.at(g).f;
}

TEST(StableRoot, LinearSpringIsOneNewtonStep) {
  const double k = 50.0, a = 1e-9, c = 0.1;  // [N/m], [m], [m/N]
  const Spring spring(k, a);
  for (double g0 : {-3e-9, 0.0, 2e-9, 7e-9}) {
    StableRootOptions o;
    o.g0 = g0;
    o.compliance = c;
    const StableRoot r = find_stable_root(spring, g0, o);
    const double exact = (g0 + c * k * a) / (1.0 + c * k);
    ASSERT_TRUE(r.found) << g0;
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(r.gap, exact, 1e-13) << g0;
    EXPECT_NEAR(r.force.f, -k * (r.gap - a), 1e-20);
    EXPECT_LE(r.evaluations, 2) << g0;
    EXPECT_NEAR(r.slope, 1.0 + c * k, 1e-12);  // dr/dg of the root found
  }
}

// r(g) = g - g0 + c A / g^2 with c A = 0.1 and g0 = 1.1 has the roots 1
// (stable: r' = 0.8), (0.1 + sqrt(0.41)) / 2 = 0.370 (unstable) and a
// negative one. On a branch that ends above the unstable root (as MD's free
// branch ends at h0) the walk stops at 1 from either side, with or without
// the slope.
TEST(StableRoot, FindsTheStableRootOfAnAttraction) {
  StableRootOptions o;
  o.g0 = 1.1;
  o.compliance = 1.0;
  o.lo = 0.6;
  for (bool known : {true, false}) {
    const InverseSquare f(0.1, known);
    for (double start : {1.1, 1.5, 5.0, 0.9, 0.7}) {
      const StableRoot r = find_stable_root(f, start, o);
      ASSERT_TRUE(r.found) << start;
      EXPECT_TRUE(r.converged);
      EXPECT_NEAR(r.gap, 1.0, 2e-13) << start << " known " << known;
      EXPECT_LT(std::abs(residual(f, r.gap, o)), 1e-13);
      EXPECT_LT(r.evaluations, 40) << start;
    }
  }
}

// Below the unstable root the attraction wins: walking down, the branch
// ends at lo first (what the contact's state machine turns into a jump-in).
TEST(StableRoot, ReportsTheBranchEndingBeforeARoot) {
  StableRootOptions o;
  o.g0 = 1.1;
  o.compliance = 1.0;
  o.lo = 0.1;
  const InverseSquare f(0.1, true);
  const StableRoot r = find_stable_root(f, 0.3, o);
  EXPECT_FALSE(r.found);
  EXPECT_GT(r.evaluations, 0);
  // A spring whose root lies above hi: the walk up ends there.
  const Spring spring(10.0, 5e-9);
  StableRootOptions s;
  s.compliance = 0.1;
  s.g0 = 4e-9;
  s.hi = 1e-9;
  EXPECT_FALSE(find_stable_root(spring, 0.0, s).found);
  s.hi = 1e-8;
  EXPECT_TRUE(find_stable_root(spring, 0.0, s).found);
}

TEST(StableRoot, BracketFailureKeepsTheLastIterate) {
  StableRootOptions o;
  o.compliance = 1.0;
  const StableRoot r = find_stable_root(NoRoot{}, 0.0, o);
  EXPECT_TRUE(r.found);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.evaluations, 81);  // the start and every bracketing step
  EXPECT_LT(r.gap, -5.0);        // it went downhill all the way
  EXPECT_DOUBLE_EQ(r.force.f, NoRoot{}.at(r.gap).f);
  EXPECT_EQ(r.slope, o.slope);   // not measured
}

// A kept equilibrium is reused as it is: no evaluation when it still holds,
// and the start is evaluated again when it lies outside the branch.
TEST(StableRoot, StartsFromAKeptForce) {
  const Spring spring(50.0, 1e-9);
  StableRootOptions o;
  o.g0 = 2e-9;
  o.compliance = 0.1;
  const StableRoot first = find_stable_root(spring, 0.0, o);
  ASSERT_TRUE(first.found);
  o.start = &first.force;
  const StableRoot again = find_stable_root(spring, first.gap, o);
  EXPECT_TRUE(again.found);
  EXPECT_EQ(again.evaluations, 0);
  EXPECT_EQ(again.gap, first.gap);
  o.hi = first.gap - 1e-10;  // the start is clamped into [lo, hi]: its force no longer applies
  const StableRoot clamped = find_stable_root(spring, first.gap, o);
  EXPECT_FALSE(clamped.found);
  EXPECT_GE(clamped.evaluations, 1);
}

TEST(StableRoot, AllocatesNothing) {
  ASSERT_TRUE(alloc_hook_installed());
  const InverseSquare f(0.1, false);
  StableRootOptions o;
  o.g0 = 1.1;
  o.compliance = 1.0;
  o.lo = 0.6;
  AllocationGuard guard;
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) sum += find_stable_root(f, 1.1 + 0.01 * i, o).gap;
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_NEAR(sum, 100.0, 1e-10);
}

}  // namespace
}  // namespace telenano::slave
