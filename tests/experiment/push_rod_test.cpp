// push-rod through the whole pipeline: a nanotube pushed near its end turns
// whole, pushed at its middle it bends and breaks, as the statics say.
#include "telenano/experiment/push_rod.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "telenano/core/error.hpp"
#include "temp_path.hpp"

namespace telenano::experiment {
namespace {

TEST(PushRod, TheEndPushTurnsItWholeAndTheMiddlePushBreaksIt) {
  const PushRodResult r = run_push_rod(push_rod_config(), {});
  // The statics for the default tube: the end push's strain at its threshold
  // stays under the breaking strain, the middle push's passes it.
  ASSERT_LT(r.predicted_end_strain, r.breaking_strain);
  ASSERT_GT(r.predicted_middle_strain, r.breaking_strain);
  EXPECT_FALSE(r.end_broken);
  EXPECT_GT(r.rotation_deg, 10.0);
  // The largest push on the tip is what the bending tube's own statics hold
  // (the world alone, the tip carried along), with the tip's push down in
  // the measurement; a flexible tube gives way below the rigid rod's A.2 threshold.
  EXPECT_NEAR(r.end_peak_force_N, r.predicted_chain_rotation_load_N, 0.15 * r.predicted_chain_rotation_load_N);
  EXPECT_LT(r.predicted_chain_rotation_load_N, r.predicted_rotation_load_N);
  EXPECT_GT(r.predicted_chain_rotation_load_N, 0.5 * r.predicted_rotation_load_N);
  EXPECT_TRUE(r.broken);
  EXPECT_EQ(r.pieces, 2u);
  EXPECT_GE(r.max_bending_strain, r.breaking_strain);
  EXPECT_LT(r.max_bending_strain, r.predicted_middle_strain);  // it broke on the way to a rigid rod's threshold
}

TEST(PushRod, WritesItsFilesAndRefusesBadValuesNamingThem) {
  ExperimentConfig c = push_rod_config();
  c.push_rod.push = 20e-9;  // the files, not the physics
  const auto out = test::temp_path("push-rod");
  try {
    (void)run_push_rod(c, out);
  } catch (const Error& e) {
    if (std::string(e.what()).find("EGL") != std::string::npos) GTEST_SKIP() << "no headless GL: " << e.what();
    throw;
  }
  for (const char* f : {"summary.json", "end_trace.csv", "end_before.png", "end_after.png", "middle_trace.csv",
                        "middle_before.png", "middle_after.png"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  std::ifstream s(out / "summary.json");
  const auto j = nlohmann::json::parse(s);
  for (const char* k : {"rotation_deg", "max_bending_strain", "broken", "pieces"}) EXPECT_TRUE(j.contains(k)) << k;
  std::filesystem::remove_all(out);

  ExperimentConfig arm = push_rod_config();
  arm.push_rod.end_arm = 0.6;  // past the tube's end
  try {
    (void)run_push_rod(arm, {});
    ADD_FAILURE() << "an arm past the end was accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("push_rod.end_arm"), std::string::npos) << e.what();
  }
  ExperimentConfig len = push_rod_config();
  len.push_rod.length = 0.0;
  EXPECT_THROW((void)run_push_rod(len, {}), InvalidParameter);
}

TEST(PushRod, TheShippedConfigurationIsTheBuiltInOne) {
  const ExperimentConfig file = load_config(TELENANO_SOURCE_DIR "/configs/push-rod.toml", paper_config());
  const ExperimentConfig built = push_rod_config();
  EXPECT_EQ(file.stack.surface, built.stack.surface);
  EXPECT_EQ(file.stack.afm.cantilever.kz, built.stack.afm.cantilever.kz);
  const PushRodParams &a = file.push_rod, &b = built.push_rod;
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.material, b.material);
  EXPECT_EQ(a.end_arm, b.end_arm);
  EXPECT_EQ(a.apex_height, b.apex_height);
  EXPECT_EQ(a.gap, b.gap);
  EXPECT_EQ(a.push, b.push);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.hold, b.hold);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
}

}  // namespace
}  // namespace telenano::experiment
