#include "telenano/objects/pushing.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace telenano::objects {
namespace {

// Notes A.2's table: P / (f L) and c / L against e / L, to its 3 decimals.
TEST(Pushing, RodRotationThresholdAndPivotMatchTheNotesTable) {
  const double f = 0.17, L = 500e-9;  // N/m, m
  struct Row {
    double e, p, c;
  };
  for (const Row r : {Row{0.0, 1.000, -0.500}, Row{0.10, 0.820, -0.410}, Row{0.25, 0.618, -0.309},
                      Row{0.40, 0.481, -0.240}, Row{0.50, 0.414, -0.207}}) {
    const double P = rod_rotation_threshold(f, L, r.e * L);
    EXPECT_NEAR(P / (f * L), r.p, 6e-4) << r.e;
    EXPECT_NEAR(rod_pivot(f, P) / L, r.c, 6e-4) << r.e;
    // Symmetric in the side pushed.
    EXPECT_DOUBLE_EQ(rod_rotation_threshold(f, L, -r.e * L), P);
  }
  // The closed forms balance force and moment (A.2): friction f per length
  // opposes the push on the push side of the pivot, helps it beyond.
  const double e = 0.3 * L, P = rod_rotation_threshold(f, L, e), c = rod_pivot(f, P);
  EXPECT_NEAR(f * (L / 2 - c) - f * (L / 2 + c), P, 1e-12 * f * L);
  const auto moment = [&](double x0, double x1) { return f * ((x1 - e) * (x1 - e) - (x0 - e) * (x0 - e)) / 2.0; };
  EXPECT_NEAR(-moment(c, L / 2) + moment(-L / 2, c), 0.0, 1e-12 * f * L * L);
}

// Notes A.3: eps = P L r_o / (8 E I), I of a tube pi (r_o^4 - r_i^4) / 4.
TEST(Pushing, RodBendingStrainIsTheNotesFormula) {
  const double ro = 5e-9, ri = ro - 0.34e-9;
  const double I = tube_second_moment(ro, ri);
  EXPECT_NEAR(I, std::numbers::pi * (std::pow(ro, 4) - std::pow(ri, 4)) / 4.0, 1e-12 * I);
  EXPECT_DOUBLE_EQ(tube_second_moment(ro, 0.0), std::numbers::pi * std::pow(ro, 4) / 4.0);
  const double P = 20e-9, L = 400e-9, E = 1e12;
  EXPECT_NEAR(rod_peak_strain(P, L, ro, E, I), P * L * ro / (8.0 * E * I), 1e-15);
  // A number: 20 nN on a 400 nm, 5 nm tube of 1 TPa.
  EXPECT_NEAR(rod_peak_strain(P, L, ro, E, I), 20e-9 * 400e-9 * 5e-9 / (8e12 * I), 1e-12);
  EXPECT_NEAR(rod_peak_strain(P, L, ro, E, I), 0.0415, 0.0005);
}

// The peak moment of a rod at its rotation threshold, found by brute force:
// the loads (friction +f beyond the A.2 pivot, -f on the push's side, P at
// e) integrated cell by cell from the free end x = -L/2, V' = q, M' = V,
// each cell's load and first moment taken exactly, the largest |M| over the
// nodes (h = L / 200000).
double brute_force_peak_moment(double f, double L, double e) {
  const double P = rod_rotation_threshold(f, L, e), c = std::copysign(1.0, e) * rod_pivot(f, P);
  const double sgn = e >= 0.0 ? 1.0 : -1.0;  // the push's side of the pivot
  const int n = 200000;
  const double h = L / n;
  // The load on [a, b] and its moment about b, for q = q_side piecewise.
  const auto piece = [&](double a, double b, double q, double& Q, double& R) {
    if (!(b > a)) return;
    Q += q * (b - a);
    R += q * (b - a) * (b - 0.5 * (a + b));
  };
  double V = 0.0, M = 0.0, peak = 0.0;
  for (int i = 0; i < n; ++i) {
    const double a = -L / 2 + i * h, b = a + h;
    double Q = 0.0, R = 0.0;
    const double qlo = sgn > 0.0 ? f : -f;  // x < c: +f for a push at e > 0
    piece(a, std::min(b, c), qlo, Q, R);
    piece(std::max(a, c), b, -qlo, Q, R);
    if (e >= a && e < b) {
      Q += P;
      R += P * (b - e);
    }
    M += V * h + R;
    V += Q;
    peak = std::max(peak, std::abs(M));
  }
  EXPECT_NEAR(V, 0.0, 1e-9 * f * L) << e;      // force balance
  EXPECT_NEAR(M, 0.0, 1e-9 * f * L * L) << e;  // moment balance: the far end is free
  return peak;
}

// e = 0 is the notes' central push, M = P L / 8 (A.3).
TEST(Pushing, RodPushPeakMomentAtTheCentreIsPLOver8) {
  for (const double L : {100e-9, 400e-9, 1.5e-6}) {
    for (const double P : {1e-12, 20e-9, 3e-6}) {
      EXPECT_NEAR(rod_push_peak_moment(P, L, 0.0), P * L / 8.0, 1e-12 * P * L / 8.0);
    }
  }
  const double ro = 5e-9, I = tube_second_moment(ro, ro - 0.34e-9), E = 1e12;
  EXPECT_NEAR(rod_push_peak_strain(20e-9, 400e-9, 0.0, ro, E, I), rod_peak_strain(20e-9, 400e-9, ro, E, I),
              1e-12 * rod_peak_strain(20e-9, 400e-9, ro, E, I));
  EXPECT_NEAR(rod_push_peak_strain(20e-9, 400e-9, 0.1e-6, ro, E, I),
              rod_push_peak_moment(20e-9, 400e-9, 0.1e-6) * ro / (E * I), 1e-15);
}

// The closed form against the brute-force integration, at the rotation
// threshold (the load pattern with q0 = f), both signs of e.
TEST(Pushing, RodPushPeakMomentMatchesABruteForceIntegration) {
  const double f = 0.17, L = 500e-9;
  for (const double r : {0.1, 0.25, 0.4}) {
    for (const double sg : {1.0, -1.0}) {
      const double e = sg * r * L, P = rod_rotation_threshold(f, L, e);
      const double M = rod_push_peak_moment(P, L, e);
      EXPECT_NEAR(M, brute_force_peak_moment(f, L, e), 1e-6 * M) << e / L;
    }
  }
}

// e/L = 0.4 at its threshold, P = f L (sqrt(1.64) - 0.8): the peak is
// f s^2 at the shear's zero, s = L (1.8 - sqrt(1.64)) / 2, so against the
// central push at its threshold f L it is 2 (1.8 - sqrt(1.64))^2 = 0.5395;
// against a central push of the same P, 2 (1.8 - sqrt(1.64))^2 / (sqrt(1.64)
// - 0.8) = 1.1225: at this arm the turning rod bends more than P L / 8.
TEST(Pushing, RodPushedNearItsEndAtItsThresholdBendsLessThanAtTheCentre) {
  const double f = 0.17, L = 500e-9, e = 0.4 * L;
  const double P = rod_rotation_threshold(f, L, e);
  const double M = rod_push_peak_moment(P, L, e);
  const double at_threshold = M / rod_push_peak_moment(f * L, L, 0.0);
  const double same_load = M / rod_push_peak_moment(P, L, 0.0);
  const double k = 1.8 - std::sqrt(1.64);
  EXPECT_NEAR(at_threshold, 2.0 * k * k, 1e-6);
  EXPECT_NEAR(at_threshold, 0.539501, 1e-6);
  EXPECT_NEAR(same_load, 2.0 * k * k / (std::sqrt(1.64) - 0.8), 1e-6);
  EXPECT_NEAR(same_load, 1.122499, 1e-6);
  // At e/L = 0.25 the same load bends it less than half as much as at the centre.
  const double e2 = 0.25 * L, P2 = rod_rotation_threshold(f, L, e2);
  const double k2 = 1.0 - (std::sqrt(1.25) - 0.5);
  EXPECT_NEAR(rod_push_peak_moment(P2, L, e2) / rod_push_peak_moment(P2, L, 0.0),
              2.0 * k2 * k2 / (std::sqrt(1.25) - 0.5), 1e-6);
  EXPECT_LT(rod_push_peak_moment(P2, L, e2) / rod_push_peak_moment(P2, L, 0.0), 0.48);
}

TEST(Pushing, RodPushPeakMomentIsSymmetricInTheSidePushed) {
  const double L = 300e-9, P = 7e-9;
  for (const double r : {0.0, 0.03, 0.1, 0.25, 0.4, 0.5}) {
    EXPECT_DOUBLE_EQ(rod_push_peak_moment(P, L, -r * L), rod_push_peak_moment(P, L, r * L)) << r;
  }
  // Past the end is the end.
  EXPECT_DOUBLE_EQ(rod_push_peak_moment(P, L, 0.7 * L), rod_push_peak_moment(P, L, 0.5 * L));
}

// Notes A.1: slide mu N_s, roll (xi N_s + mu_t N_t R) / h, spin (3 pi/16) mu N_s a / e.
TEST(Pushing, SphereThresholdsAreTheNotesFormulas) {
  const double W = 0.266, R = 25e-9;
  EXPECT_NEAR(dmt_pull_off(W, R), 2.0 * std::numbers::pi * W * R, 1e-20);
  EXPECT_NEAR(reduced_radius(30e-9, 25e-9), 30.0 * 25.0 / 55.0 * 1e-9, 1e-20);
  EXPECT_DOUBLE_EQ(reduced_radius(R, std::numeric_limits<double>::infinity()), R);
  const double Ns = substrate_load(1e-15, 40e-9, 2e-9);
  EXPECT_DOUBLE_EQ(Ns, 1e-15 + 40e-9 + 2e-9);
  EXPECT_DOUBLE_EQ(substrate_load(0.0, 1e-9, -5e-9), 0.0);  // lifted off: no load
  EXPECT_DOUBLE_EQ(slide_threshold(0.35, Ns), 0.35 * Ns);
  const double xi = 0.0085 * R;
  EXPECT_DOUBLE_EQ(roll_threshold(xi, Ns, R, 0.0, 0.0, R), xi * Ns / R);
  EXPECT_DOUBLE_EQ(roll_threshold(xi, Ns, R, 0.3, 5e-9, R), (xi * Ns + 0.3 * 5e-9 * R) / R);
  EXPECT_TRUE(std::isinf(roll_threshold(xi, Ns, 0.0, 0.0, 0.0, R)));
  const double a = dmt_contact_radius(R, Ns, 50e9);
  EXPECT_NEAR(a * a * a, R * Ns / (4.0 / 3.0 * 50e9), 1e-12 * a * a * a);
  EXPECT_NEAR(spin_threshold(0.35, Ns, a, 10e-9), 3.0 * std::numbers::pi / 16.0 * 0.35 * Ns * a / 10e-9, 1e-20);
  EXPECT_TRUE(std::isinf(spin_threshold(0.35, Ns, a, 0.0)));
}

// The lowest threshold wins; xi / h << mu_s, so a free sphere rolls first (A.1).
TEST(Pushing, LowestThresholdChoosesTheMode) {
  EXPECT_EQ(lowest_sphere_mode({1.0, 2.0, 3.0}), PushMode::kSliding);
  EXPECT_EQ(lowest_sphere_mode({2.0, 1.0, 3.0}), PushMode::kRolling);
  EXPECT_EQ(lowest_sphere_mode({2.0, 3.0, 1.0}), PushMode::kSpinning);
  EXPECT_DOUBLE_EQ(lowest_sphere_threshold({2.0, 3.0, 1.0}), 1.0);
  const double R = 25e-9, Ns = 40e-9;
  const SphereThresholds t{slide_threshold(0.35, Ns), roll_threshold(0.0085 * R, Ns, R, 0.0, 0.0, R),
                           spin_threshold(0.35, Ns, 1e-9, 0.0)};
  EXPECT_EQ(lowest_sphere_mode(t), PushMode::kRolling);
  EXPECT_EQ(mode_name(PushMode::kRotating), "rotating");
  EXPECT_EQ(mode_name(PushMode::kBroken), "broken");
}

}  // namespace
}  // namespace telenano::objects
