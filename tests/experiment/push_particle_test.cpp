// push-particle through the whole pipeline: the measured break-away beside
// the statics' prediction, the sphere's travel, its files, its bad input.
#include "telenano/experiment/push_particle.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "telenano/core/error.hpp"
#include "telenano/objects/pushing.hpp"
#include "temp_path.hpp"

namespace telenano::experiment {
namespace {

TEST(PushParticle, TheSphereBreaksAwayAtThePredictedLoadAndGoesTheWholePush) {
  const ExperimentConfig c = push_config();
  const PushParticleResult r = run_push_particle(c, {});
  // The statics' threshold for this geometry (docs/objects.md): a 25 nm gold
  // sphere rolls at a few tenths of a nN, far below its ~15 nN to slide.
  EXPECT_EQ(r.predicted_mode, "rolling");
  EXPECT_GT(r.predicted_critical_force_N, 0.2e-9);
  EXPECT_LT(r.predicted_critical_force_N, 1e-9);
  EXPECT_NEAR(r.critical_force_N, r.predicted_critical_force_N, 0.1 * r.predicted_critical_force_N);
  EXPECT_EQ(r.mode, "rolling");
  EXPECT_GE(r.distance_m, 0.9 * r.push_distance_m);
  EXPECT_LE(r.distance_m, r.push_distance_m + 5e-9);  // it goes with the tip, not beyond it
  EXPECT_LT(r.lateral_deviation_m, 10e-9);
  // Before the push the sphere, adhered to the tip once the van der Waals tail
  // pulled them together, only follows the servo's jitter: it stays within a nm.
  for (const TraceRow& row : r.trace) {
    if (row.t < c.push_particle.hold) {
      ASSERT_LT((row.object_S - r.trace.front().object_S).norm(), 1e-9) << "at t = " << row.t << " s";
    }
  }
  // The sensor's reading is a tick's mean: the pushes last substeps, and the
  // adhesion pulls the tip towards the sphere in between, so the reading
  // stays within the push plus the x channel's ADC step (0.16 nN) and noise.
  EXPECT_LT(std::abs(r.sensed_critical_force_N), r.critical_force_N + 2.0 * 0.16e-9);
}

TEST(PushParticle, AKineticThresholdBelowTheStaticOneGivesStickSlip) {
  ExperimentConfig c =
      parse_config("[objects]\nkinetic_fraction = 0.5\n[push_particle]\npush = 60e-9\n", "stick.toml", push_config());
  ASSERT_EQ(c.stack.object_world.kinetic_fraction, 0.5);
  const PushParticleResult r = run_push_particle(c, {});
  EXPECT_EQ(r.mode, "stick-slip");
  EXPECT_GT(r.slip_events, 3u);
  // Each slip releases the load to half the threshold: the sphere still goes with the tip.
  EXPECT_GE(r.distance_m, 0.8 * r.push_distance_m);
}

TEST(PushParticle, PredictionIsTheLowestThresholdAtTheContactsGeometry) {
  objects::ObjectState o;
  o.radius = 25e-9;
  o.friction = 0.3;
  o.adhesion = 40e-9;
  o.weight = 0.0;
  objects::ObjectWorldParameters w;
  // A horizontal push at the centre's height: nz = 0, h = R. Roll: F = xi N_s / (R - mu_t R).
  const BreakAwayPrediction p = predict_break_away(o, w, 30e-9, 25e-9);
  const double xi = w.rolling_distance_per_radius * o.radius;
  EXPECT_NEAR(p.lateral_force, xi * o.adhesion / (o.radius - w.tip_friction * o.radius), 1e-15);
  EXPECT_EQ(p.mode, objects::PushMode::kRolling);
  EXPECT_NEAR(p.push_angle, 0.0, 1e-12);
  // Without rolling resistance to beat, sliding: mu N_s when the push is horizontal.
  w.rolling_distance_per_radius = 1.0;
  const BreakAwayPrediction s = predict_break_away(o, w, 30e-9, 25e-9);
  EXPECT_EQ(s.mode, objects::PushMode::kSliding);
  EXPECT_NEAR(s.lateral_force, o.friction * o.adhesion, 1e-15);
}

TEST(PushParticle, WritesItsFilesAndRefusesBadValuesNamingThem) {
  ExperimentConfig c = push_config();
  c.push_particle.push = 30e-9;  // a short run: the files, not the physics
  const auto out = test::temp_path("push-particle");
  try {
    (void)run_push_particle(c, out);
  } catch (const Error& e) {
    if (std::string(e.what()).find("EGL") != std::string::npos) GTEST_SKIP() << "no headless GL: " << e.what();
    throw;
  }
  for (const char* f : {"trace.csv", "summary.json", "force.png", "before.png", "after.png", "session.tnrec"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  std::ifstream trace(out / "trace.csv");
  std::string header;
  std::getline(trace, header);
  EXPECT_NE(header.find(",object_x_m,object_y_m"), std::string::npos) << header;
  std::ifstream s(out / "summary.json");
  const auto j = nlohmann::json::parse(s);
  for (const char* k : {"critical_force_N", "predicted_critical_force_N", "mode", "push_distance_m", "distance_m",
                        "lateral_deviation_m"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["push_distance_m"].get<double>(), 30e-9);
  std::filesystem::remove_all(out);

  for (auto bad : {&PushParticleParams::radius, &PushParticleParams::push, &PushParticleParams::speed}) {
    ExperimentConfig b = push_config();
    b.push_particle.*bad = -1.0;
    EXPECT_THROW((void)run_push_particle(b, {}), InvalidParameter);
  }
  ExperimentConfig high = push_config();
  high.push_particle.apex_height = 60e-9;  // over the sphere's top
  try {
    (void)run_push_particle(high, {});
    ADD_FAILURE() << "a tip above the sphere was accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("push_particle.apex_height"), std::string::npos) << e.what();
  }
}

TEST(PushParticle, TheShippedConfigurationIsTheBuiltInOne) {
  const ExperimentConfig file = load_config(TELENANO_SOURCE_DIR "/configs/push-particle.toml", paper_config());
  const ExperimentConfig built = push_config();
  EXPECT_EQ(file.stack.surface, built.stack.surface);
  const PushParticleParams &a = file.push_particle, &b = built.push_particle;
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.material, b.material);
  EXPECT_EQ(a.apex_height, b.apex_height);
  EXPECT_EQ(a.gap, b.gap);
  EXPECT_EQ(a.push, b.push);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.hold, b.hold);
}

}  // namespace
}  // namespace telenano::experiment
