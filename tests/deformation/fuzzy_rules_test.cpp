#include "telenano/deformation/fuzzy_rules.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "telenano/surface/height_map.hpp"

namespace telenano::deformation {
namespace {

constexpr double kA = 5e-9;     // contact radius [m]
constexpr double kD0 = 2e-9;    // depth [m]
constexpr double kK = 1.6;      // spread per contact radius [-]
constexpr double kQ = kK * kA;  // spread on a flat scan [m]

// A 1 um x 1 um map whose height is f(x, y) at every pixel centre.
template <class F>
surface::HeightMap map_of(F f, std::size_t n = 200) {
  surface::HeightMap m = surface::make_height_map(n, n, 1e-6, 1e-6);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c) m.set(r, c, f(m.x_of_col(c), m.y_of_row(r)));
  return m;
}

RuleParams params() { return {kK, 1e-12}; }
TipContact contact_at(double x, double y) { return {x, y, kD0, kA}; }

TEST(FuzzyRules, MembershipIsEquation8) {
  EXPECT_EQ(membership(3.0, 3.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(membership(5.0, 3.0, 2.0), std::exp(-1.0));
  EXPECT_DOUBLE_EQ(membership(1.0, 3.0, 2.0), std::exp(-1.0));
}

TEST(FuzzyRules, FourRulesAreMirrorImagesOnAFlatSurface) {
  const auto flat = map_of([](double, double) { return 3e-9; });
  const RuleSet s = make_rules(flat, contact_at(0.5e-6, 0.4e-6), params());
  for (const QuadrantRule& r : s.rules) {
    EXPECT_DOUBLE_EQ(r.qx, kQ);
    EXPECT_DOUBLE_EQ(r.qy, kQ);
    EXPECT_EQ(r.px, 0.5e-6);
    EXPECT_EQ(r.py, 0.4e-6);
  }
  // Mirror points in the four quadrants give the same deformation (to
  // rounding of x0 +- u), and the dent is round: D depends on r only.
  for (double u : {1e-9, 4e-9, 9e-9}) {
    for (double v : {0.5e-9, 3e-9, 12e-9}) {
      const double d1 = rule_output(s, 0.5e-6 + u, 0.4e-6 + v);
      EXPECT_NEAR(rule_output(s, 0.5e-6 - u, 0.4e-6 + v), d1, 1e-12 * kD0);
      EXPECT_NEAR(rule_output(s, 0.5e-6 - u, 0.4e-6 - v), d1, 1e-12 * kD0);
      EXPECT_NEAR(rule_output(s, 0.5e-6 + u, 0.4e-6 - v), d1, 1e-12 * kD0);
      const double r2 = u * u + v * v;
      EXPECT_NEAR(d1, -kD0 * std::exp(-r2 / (kQ * kQ)), 1e-9 * kD0);
    }
  }
  EXPECT_EQ(quadrant_of(s, 0.6e-6, 0.5e-6), 0);
  EXPECT_EQ(quadrant_of(s, 0.4e-6, 0.5e-6), 1);
  EXPECT_EQ(quadrant_of(s, 0.4e-6, 0.3e-6), 2);
  EXPECT_EQ(quadrant_of(s, 0.6e-6, 0.3e-6), 3);
}

TEST(FuzzyRules, DepthAtTheContactPointIsExactlyD0) {
  // On a rough, sloped scan too: the four rules meet at the contact point.
  const auto rough = map_of([](double x, double y) { return 4e-9 * std::sin(2e7 * x) + 0.3 * y; });
  for (double x : {0.2e-6, 0.51e-6, 0.777e-6}) {
    const RuleSet s = make_rules(rough, contact_at(x, 0.3e-6), params());
    EXPECT_EQ(rule_output(s, x, 0.3e-6), -kD0);
  }
}

TEST(FuzzyRules, ShapeTendsToZeroAwayFromTheContact) {
  const auto flat = map_of([](double, double) { return 0.0; });
  const RuleSet s = make_rules(flat, contact_at(0.5e-6, 0.5e-6), params());
  EXPECT_NEAR(rule_output(s, 0.5e-6 + 3 * kQ, 0.5e-6), -kD0 * std::exp(-9.0), 1e-12 * kD0);
  EXPECT_LT(std::abs(rule_output(s, 0.5e-6 + 5 * kQ, 0.5e-6 - 2 * kQ)), 1e-12 * kD0);
  double prev = -kD0;
  for (int i = 1; i <= 40; ++i) {  // monotone rise towards 0 along a diagonal
    const double t = 0.2 * i * kQ;
    const double d = rule_output(s, 0.5e-6 - t, 0.5e-6 - t);
    EXPECT_GT(d, prev);
    EXPECT_LE(d, 0.0);
    prev = d;
  }
}

TEST(FuzzyRules, SlopeShortensTheSpreadOnItsSide) {
  // A plane rising along x by g: the x spreads shrink to q / sqrt(1 + g^2),
  // the y spreads keep q.
  const double g = 0.75;
  const auto plane = map_of([g](double x, double) { return g * x; });
  const RuleSet s = make_rules(plane, contact_at(0.5e-6, 0.5e-6), params());
  for (const QuadrantRule& r : s.rules) {
    EXPECT_NEAR(r.qx, kQ / std::sqrt(1 + g * g), 1e-6 * kQ);
    EXPECT_NEAR(r.qy, kQ, 1e-6 * kQ);
  }
  // A step up on the right only: the right spread is shorter than the left.
  const auto step = map_of([](double x, double) { return x > 0.5e-6 + 0.5 * kQ ? 20e-9 : 0.0; }, 1000);
  const RuleSet t = make_rules(step, contact_at(0.5e-6, 0.5e-6), params());
  EXPECT_LT(t.rules[0].qx, 0.5 * kQ);
  EXPECT_EQ(t.rules[0].qx, t.rules[3].qx);
  EXPECT_DOUBLE_EQ(t.rules[1].qx, kQ);
  EXPECT_EQ(t.rules[1].qx, t.rules[2].qx);
}

TEST(FuzzyRules, ContinuousAcrossQuadrantBorders) {
  // Different spreads on every side (a corner of two slopes) still give one
  // continuous surface: across x = x0 the rules share q_y and A_x(x0) = 1.
  const auto corner = map_of([](double x, double y) { return std::abs(x - 0.5e-6) * 0.8 + std::max(y - 0.5e-6, 0.0) * 0.4; }, 1000);
  const RuleSet s = make_rules(corner, contact_at(0.5e-6, 0.5e-6), params());
  EXPECT_NE(s.rules[0].qy, s.rules[3].qy);  // the test has teeth: sides differ
  const double eps = 1e-6 * kQ;
  for (int i = -20; i <= 20; ++i) {
    const double t = 0.25 * i * kQ;
    // Vertical border x = x0 and horizontal border y = y0.
    const double jump_x = rule_output(s, 0.5e-6 - eps, 0.5e-6 + t) - rule_output(s, 0.5e-6 + eps, 0.5e-6 + t);
    const double jump_y = rule_output(s, 0.5e-6 + t, 0.5e-6 - eps) - rule_output(s, 0.5e-6 + t, 0.5e-6 + eps);
    EXPECT_LT(std::abs(jump_x), 1e-9 * kD0) << t;
    EXPECT_LT(std::abs(jump_y), 1e-9 * kD0) << t;
  }
}

TEST(FuzzyRules, FullGridEvaluationAddsTheRuleOutputToTheScan) {
  const auto rough = map_of([](double x, double y) { return 1e-9 * std::cos(3e7 * x + 1e7 * y); }, 64);
  const RuleSet s = make_rules(rough, contact_at(0.5e-6, 0.5e-6), {kK * 10, 1e-12});
  surface::HeightMap out = rough;
  apply_rules_full(rough, s, out);
  for (std::size_t r = 0; r < 64; r += 7)
    for (std::size_t c = 0; c < 64; c += 5)
      EXPECT_EQ(out.at(r, c), static_cast<double>(static_cast<surface::Sample>(
                                  rough.at(r, c) + rule_output(s, rough.x_of_col(c), rough.y_of_row(r)))));
}

}  // namespace
}  // namespace telenano::deformation
