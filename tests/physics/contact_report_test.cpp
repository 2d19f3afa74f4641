#include "telenano/physics/contact_report.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "telenano/core/error.hpp"

namespace telenano::physics {
namespace {

// The demo's pair: a 30 nm silicon tip on silicon, w = 0.48 J/m^2, z0 = 0.3 nm.
MaugisDugdaleParameters report_pair() {
  MaugisDugdaleParameters p;
  p.radius = 30e-9;
  p.tip = {169e9, 0.3};
  p.sample = {169e9, 0.3};
  p.work_of_adhesion = 0.48;
  p.z0 = 0.3e-9;
  return p;
}

// The keys `telenano contact md --json` prints, with the model's values.
TEST(ContactReport, MdReportHoldsTheModelsFigures) {
  const MaugisDugdaleContact m(report_pair());
  const nlohmann::json j = md_report(m);
  EXPECT_EQ(j.size(), 10u);
  EXPECT_EQ(j["lambda"].get<double>(), m.lambda());
  EXPECT_EQ(j["pull_off_force"].get<double>(), m.pull_off_force());
  EXPECT_EQ(j["jump_in_separation"].get<double>(), m.jump_in_separation());
  EXPECT_EQ(j["displacement_unit"].get<double>(), m.units().displacement);
  const nlohmann::json p = md_points_report(m.model().points());
  EXPECT_EQ(p["P_c"].get<double>(), m.model().points().P_c);
  const ForceCurveSummary s{-1.0, 2.0, 3.0, 4.0, 5.0};
  const nlohmann::json c = curve_report(s, 7);
  EXPECT_EQ(c["samples"].get<std::size_t>(), 7u);
  EXPECT_EQ(c["hysteresis_energy"].get<double>(), 5.0);
}

// The model's own pull-off and jump-in give back its w and z0.
TEST(ContactReport, FitAdhesionRecoversWAndZ0) {
  const MaugisDugdaleContact m(report_pair());
  const AdhesionFit f = fit_adhesion(30e-9, {169e9, 0.3}, {169e9, 0.3}, m.pull_off_force(), m.jump_in_separation());
  EXPECT_NEAR(f.z0, 0.3e-9, 1e-9 * 0.3e-9);
  EXPECT_NEAR(f.work_of_adhesion, 0.48, 1e-9);
  EXPECT_NEAR(f.pull_off_force, m.pull_off_force(), 1e-9 * std::abs(m.pull_off_force()));
  EXPECT_NEAR(f.lambda, m.lambda(), 1e-6);
  EXPECT_GT(f.iterations, 0);
  EXPECT_LT(f.iterations, 100);
}

// Near the DMT end (a stiff, weakly adhesive pair) and the JKR end (soft, sticky).
TEST(ContactReport, FitAdhesionWorksAcrossLambda) {
  for (const auto& [E, w] : {std::pair{400e9, 0.02}, std::pair{1e9, 2.0}}) {
    MaugisDugdaleParameters p = report_pair();
    p.tip = p.sample = {E, 0.3};
    p.work_of_adhesion = w;
    const MaugisDugdaleContact m(p);
    const AdhesionFit f = fit_adhesion(p.radius, p.tip, p.sample, m.pull_off_force(), m.jump_in_separation());
    EXPECT_NEAR(f.work_of_adhesion, w, 1e-8 * w) << "lambda " << m.lambda();
  }
}

TEST(ContactReport, FitAdhesionRefusesBadMeasurements) {
  const ElasticBody si{169e9, 0.3};
  EXPECT_THROW(fit_adhesion(30e-9, si, si, 1e-9, 0.3e-9), InvalidParameter);     // a repulsive pull-off
  EXPECT_THROW(fit_adhesion(30e-9, si, si, -80e-9, -1.0), InvalidParameter);     // a negative jump-in
  EXPECT_THROW(fit_adhesion(30e-9, si, si, -1e3, 0.3e-9), InvalidParameter);     // no w reaches it
  EXPECT_THROW(fit_adhesion(-30e-9, si, si, -80e-9, 0.3e-9), InvalidParameter);  // the model's own check
}

}  // namespace
}  // namespace telenano::physics
