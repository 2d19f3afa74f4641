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
