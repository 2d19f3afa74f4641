// The hand metrics (hand_metrics.hpp) on series with a known answer.
#include "telenano/experiment/hand_metrics.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace telenano::experiment {
namespace {

std::vector<TraceRow> rows_of(const std::vector<Vec3>& f, std::size_t first_contact) {
  std::vector<TraceRow> rows(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    rows[k].f_DM = f[k];
    rows[k].contact = k >= first_contact;
  }
  return rows;
}

TEST(HandMetrics, AConstantForceHasNoJitter) {
  const std::vector<Vec3> f(50, Vec3(0.3, -0.4, 1.2));  // |f| = 1.3 N
  const HandMetrics m = hand_metrics(rows_of(f, 20));
  EXPECT_DOUBLE_EQ(m.jitter_N, 0.0);
  EXPECT_DOUBLE_EQ(m.jitter_fraction, 0.0);
  EXPECT_NEAR(m.peak_N, 1.3, 1e-15);
  EXPECT_NEAR(m.free_rms_N, 1.3, 1e-15);
  EXPECT_EQ(m.free_ticks, 20u);
}

TEST(HandMetrics, AnAlternatingForceJittersByTwiceItsAmplitude) {
  // +-a along z: every step is 2a, |f| = a throughout.
  const double a = 0.25;
  std::vector<Vec3> f;
  for (int k = 0; k < 41; ++k) f.emplace_back(0.0, 0.0, k % 2 == 0 ? a : -a);
  const HandMetrics m = hand_metrics(rows_of(f, 41));  // never in contact: free throughout
  EXPECT_NEAR(m.jitter_N, 2 * a, 1e-15);
  EXPECT_NEAR(m.peak_N, a, 1e-15);
  EXPECT_NEAR(m.jitter_fraction, 2.0, 1e-14);
  EXPECT_NEAR(m.free_rms_N, a, 1e-15);
  EXPECT_EQ(m.free_ticks, 41u);
}

TEST(HandMetrics, ARampStepsByItsSlopeAndTheFreePartIsTakenBeforeTheFirstContact) {
  // f(k) = (k, 0, 0) mN for k = 0 .. 3, then contact: steps of 1 mN; the free
  // part 0, 1, 2 mN has RMS sqrt(5/3) mN.
  const std::vector<Vec3> f = {Vec3(0, 0, 0), Vec3(1e-3, 0, 0), Vec3(2e-3, 0, 0), Vec3(3e-3, 0, 0)};
  const HandMetrics m = hand_metrics(rows_of(f, 3));
  EXPECT_NEAR(m.jitter_N, 1e-3, 1e-18);
  EXPECT_NEAR(m.peak_N, 3e-3, 1e-18);
  EXPECT_EQ(m.free_ticks, 3u);
  EXPECT_NEAR(m.free_rms_N, 1e-3 * std::sqrt(5.0 / 3.0), 1e-18);
}

TEST(HandMetrics, ContactFromTheFirstTickLeavesNoFreeTicks) {
  const HandMetrics m = hand_metrics(rows_of({Vec3(1, 0, 0), Vec3(0, 1, 0)}, 0));
  EXPECT_EQ(m.free_ticks, 0u);
  EXPECT_EQ(m.free_rms_N, 0.0);
  EXPECT_NEAR(m.jitter_N, std::sqrt(2.0), 1e-15);
}

TEST(HandMetrics, TooShortASeriesHasNoJitter) {
  EXPECT_EQ(rms_step(std::vector<Vec3>{}), 0.0);
  EXPECT_EQ(rms_step(std::vector<Vec3>{Vec3(1, 2, 3)}), 0.0);
  EXPECT_EQ(peak_norm(std::vector<Vec3>{}), 0.0);
  EXPECT_EQ(rms_norm(std::vector<Vec3>{}), 0.0);
  const HandMetrics m = hand_metrics({});
  EXPECT_EQ(m.peak_N, 0.0);
  EXPECT_EQ(m.jitter_fraction, 0.0);
}

}  // namespace
}  // namespace telenano::experiment
