#include "telenano/experiment/approach_retract.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"

namespace telenano::experiment {
namespace {

// The paper's pair through the exact contact model: lambda = 0.358, between
// the DMT (2 pi w R) and JKR (1.5 pi w R) pull-offs, nearer DMT; the swept
// curve jumps in and off where the model says (to one sample, 1 pm).
TEST(ApproachRetract, TheModelCurveOfThePapersPairPullsOffWhereTheModelSays) {
  const ModelCurveConfig config;
  const ModelCurve r = run_model_curve(config);
  const physics::MaugisDugdaleParameters& p = config.contact;
  EXPECT_NEAR(r.lambda, 0.358, 5e-4);
  const double dmt = -2.0 * kPi * p.work_of_adhesion * p.radius, jkr = -1.5 * kPi * p.work_of_adhesion * p.radius;
  EXPECT_LT(r.model_pull_off_force, jkr);
  EXPECT_GT(r.model_pull_off_force, dmt);
  EXPECT_NEAR(r.model_pull_off_force, -80.7e-9, 0.1e-9);
  const double step = (config.start - config.end) / static_cast<double>(config.points - 1);
  EXPECT_NEAR(r.summary.jump_in_separation, r.model_jump_in, step);
  EXPECT_NEAR(r.summary.jump_off_separation, r.model_jump_off, step);
  EXPECT_EQ(r.samples.size(), 2 * config.points);
  EXPECT_GT(r.summary.hysteresis_energy, 0.0);  // jump-in and jump-off differ: work is lost
}

// The instrument: the sensed pull-off is the model's to within 5 % (the
// bridge's noise and ADC, the tick-sampled retract), it retracts at the
// requested force (plus one tick of approach, < 1 nN), and it jumps off
// farther out than it jumped in (the cantilever's compliance).
TEST(ApproachRetract, TheInstrumentTouchesTheHighestPointAndFeelsThePullOff) {
  const InstrumentTouch r = run_instrument_touch("synthetic:tips,xres=128,yres=128", 100e-9);
  EXPECT_EQ(r.xres, 128u);
  EXPECT_NEAR(r.pull_off_force, -80.6e-9, 0.05 * 80.6e-9);
  EXPECT_GE(r.max_force, 100e-9);
  EXPECT_LT(r.max_force, 101e-9);
  EXPECT_GT(r.jump_in_gap, 0.0);
  EXPECT_GT(r.jump_off_gap, r.jump_in_gap);
  EXPECT_GT(r.kz, 1.0);
}

TEST(ApproachRetract, RefusesANonPositiveForceAndAMissingFile) {
  try {
    run_instrument_touch("synthetic:tips,xres=64,yres=64", 0.0);
    FAIL() << "a zero force accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "max_force");
  }
  EXPECT_THROW(run_instrument_touch("/nonexistent/scan.gwy", 100e-9), FileError);
}

}  // namespace
}  // namespace telenano::experiment
