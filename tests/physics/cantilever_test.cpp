// The paper's worked example (Sec. 5): l = 155 um, w = 50 um, t = 3 um,
// H = 3 um, theta = 15 deg, kz = 8 N/m.
#include "telenano/physics/cantilever.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"
#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"

namespace telenano::physics {
namespace {

CantileverParameters paper_example(double nu = 0.27) {
  CantileverParameters p;
  p.length = 155e-6;
  p.width = 50e-6;
  p.thickness = 3e-6;
  p.tip_height = 3e-6;
  p.tilt = 15.0 * kPi / 180.0;
  p.poisson = nu;
  p.kz = 8.0;
  return p;
}

TEST(Cantilever, PaperWorkedExample) {
  const Cantilever c(paper_example());
  const double S = 3.0 / 155.0;
  EXPECT_DOUBLE_EQ(c.S(), S);
  // Exact formula values; the paper rounds them to 276 and 2222 N/m.
  EXPECT_NEAR(c.kxz(), 2.0 / (3.0 * S) * 8.0, 1e-9);
  EXPECT_NEAR(c.kxz(), 275.5556, 1e-4);
  EXPECT_NEAR(c.ky(), 2222.2222, 1e-4);
  EXPECT_NEAR(c.kx(), 8.0 / (3.0 * S * S), 1e-9);
  // d_theta = 0.036 Fx - 0.12 Fz [m/N] in the paper (rounded to 2 digits).
  EXPECT_NEAR(c.dtheta_per_fx(), 0.035857, 1e-6);
  EXPECT_NEAR(c.dtheta_per_fz(), -0.119801, 1e-6);
  EXPECT_NEAR(c.dtheta_per_fx(), 0.036, 0.0005);
  EXPECT_NEAR(c.dtheta_per_fz(), -0.12, 0.0005);
  EXPECT_NEAR(c.normal_deflection(1e-9, 2e-9), 0.035857e-9 - 2 * 0.119801e-9, 2e-15);
}

// k_phi = 2 kz / (3 (1 + nu) S^2): the paper's 11225 N/m is what nu = 0.2683
// gives; nu = 0.27 gives 11210.2 (0.13 % lower, the paper's rounding of nu);
// the text's nu ~ 0.33 gives 10704.6, i.e. the 10705 quoted from it.
TEST(Cantilever, TorsionalStiffnessAndWhichPoissonRatio) {
  EXPECT_NEAR(Cantilever(paper_example(0.27)).k_phi(), 11210.2, 0.1);
  EXPECT_NEAR(Cantilever(paper_example(0.33)).k_phi(), 10704.6, 0.1);
  EXPECT_NEAR(Cantilever(paper_example(0.33)).k_phi(), 10705.0, 0.5);
  EXPECT_NEAR(Cantilever(paper_example(0.2683)).k_phi(), 11225.0, 1.0);
}

TEST(Cantilever, FailureResonanceNoiseAndDesignCheck) {
  auto p = paper_example();
  p.kz.reset();
  p.youngs_modulus = 169e9;
  p.yield_strength = 7e9;
  p.density = 2329.0;
  const Cantilever c(p);
  // eq. 1 gives ~15 N/m with E = 169 GPa (the paper's note)
  EXPECT_NEAR(c.kz(), 169e9 * 50e-6 * 27e-18 / (4.0 * std::pow(155e-6, 3)), 1e-9);
  EXPECT_NEAR(c.kz(), 15.32, 0.01);
  EXPECT_NEAR(*c.max_deflection(), 2.0 * 155e-6 * 155e-6 * 7e9 / (3.0 * 169e9 * 3e-6), 1e-15);
  EXPECT_NEAR(*c.max_normal_force(), 50e-6 * 9e-12 * 7e9 / (6.0 * 155e-6), 1e-12);
  const double f0 =
      1.87510407 * 1.87510407 / (2.0 * kPi) * 3e-6 / (155e-6 * 155e-6) * std::sqrt(169e9 / (12.0 * 2329.0));
  EXPECT_NEAR(*c.resonance_frequency(), f0, 1e-6);
  EXPECT_NEAR(*c.resonance_frequency(), 171.8e3, 0.1e3);
  EXPECT_NEAR(c.thermal_noise(300.0), std::sqrt(kBoltzmann * 300.0 / c.kz()), 1e-20);
  EXPECT_EQ(c.thermal_noise(std::numeric_limits<double>::quiet_NaN()), 0.0);
  EXPECT_NEAR(c.torsion_design_ratio(), 50.0 * 3.0 / (155.0 * 3.0), 1e-12);
  EXPECT_NEAR(c.lateral_deflection(1e-9), 1e-9 / c.k_phi() + 1e-9 / c.ky(), 1e-20);
  // without E and Sy the limits are unknown
  EXPECT_FALSE(Cantilever(paper_example()).max_deflection());
  EXPECT_FALSE(Cantilever(paper_example()).resonance_frequency());
}

TEST(Cantilever, RejectsBadParametersNamingThem) {
  auto name_of = [](CantileverParameters p) -> std::string {
    try {
      Cantilever c(p);
    } catch (const InvalidParameter& e) {
      return e.parameter();
    }
    return "";
  };
  auto p = paper_example();
  p.length = -1.0;
  EXPECT_EQ(name_of(p), "length");
  p = paper_example();
  p.poisson = 0.5;
  EXPECT_EQ(name_of(p), "poisson");
  p = paper_example();
  p.tilt = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(name_of(p), "tilt");
  p = paper_example();
  p.kz.reset();
  EXPECT_EQ(name_of(p), "kz");
  p = paper_example();
  p.density = 0.0;
  EXPECT_EQ(name_of(p), "density");
}

// Torsion (Neumeister & Ducker 1994): k_rot = G w t^3 / (3 l), G = E / (2 (1 + nu)),
// referred to the tip k_phi = k_rot / H^2. With E w t^3 = 4 l^3 kz (eq. 1) this is
// the paper's 2 kz / (3 (1 + nu) S^2). Hand values (l = 155, w = 50, t = H = 3 um, nu = 0.27):
//   kz = 8 N/m (calibrated):          k_phi = 11210.26538349373 N/m
//   kz from E = 169 GPa (15.317 N/m): k_phi = G w t^3 / (3 l H^2) = 21463.04292608586 N/m
TEST(Cantilever, TorsionFromTheRectangularSection) {
  const Cantilever c(paper_example());
  EXPECT_NEAR(c.k_phi(), 11210.26538349373, 1e-9 * 11210.26538349373);
  CantileverParameters p = paper_example();
  p.kz.reset();
  p.youngs_modulus = 169e9;
  const Cantilever ce(p);
  const double g = 169e9 / (2.0 * 1.27);
  EXPECT_NEAR(ce.k_phi(), g * 50e-6 * 27e-18 / (3.0 * 155e-6 * 9e-12), 1e-9 * ce.k_phi());
  EXPECT_NEAR(ce.k_phi(), 21463.04292608586, 1e-9 * 21463.04292608586);
}

// The end angles per metre of tip motion and the twist's share of d_y:
// 3/(2 l) = 9677.419354838710 rad/m, 1/H = 333333.3333333333 rad/m,
// ky / (k_phi + ky) = 2222.222 / 13432.488 = 0.16543638732088584.
TEST(Cantilever, EndAnglesAndTorsionFraction) {
  const Cantilever c(paper_example());
  EXPECT_NEAR(c.slope_per_deflection(), 9677.419354838710, 1e-9 * 9677.419354838710);
  EXPECT_NEAR(c.twist_per_lateral_displacement(), 333333.3333333333, 1e-9 * 333333.3333333333);
  EXPECT_NEAR(c.torsion_fraction(), 0.16543638732088584, 1e-9 * 0.16543638732088584);
  EXPECT_NEAR(c.torsion_fraction() * c.lateral_deflection(1e-9), 1e-9 / c.k_phi(), 1e-24);
}

TEST(Cantilever, QueriesAllocateNothing) {
  const Cantilever c(paper_example());
  AllocationGuard guard;
  double s = c.normal_deflection(1e-9, 1e-9) + c.lateral_deflection(1e-9) + c.thermal_noise(300.0);
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_GT(s, -1.0);
}

}  // namespace
}  // namespace telenano::physics
