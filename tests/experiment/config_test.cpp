#include "telenano/experiment/config.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::experiment {
namespace {

std::string error_of(const std::string& text) {
  try {
    (void)parse_config(text, "test.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(ExperimentConfig, ShippedPaperFileHoldsThePaperDefaults) {
  const ExperimentConfig file = load_config(TELENANO_SOURCE_DIR "/configs/paper.toml");
  const ExperimentConfig built = paper_config();
  const runtime::StackConfig& a = file.stack;
  const runtime::StackConfig& b = built.stack;
  EXPECT_EQ(a.surface, b.surface);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.start_clearance, b.start_clearance);
  EXPECT_EQ(a.afm.interaction.contact.radius, 30e-9);
  EXPECT_EQ(a.afm.interaction.contact.tip.youngs_modulus, 169e9);
  EXPECT_EQ(a.afm.interaction.contact.tip.poisson, 0.3);
  EXPECT_EQ(a.afm.interaction.contact.work_of_adhesion, b.afm.interaction.contact.work_of_adhesion);
  EXPECT_EQ(a.afm.interaction.contact.z0, b.afm.interaction.contact.z0);
  EXPECT_EQ(a.afm.interaction.van_der_waals, b.afm.interaction.van_der_waals);
  EXPECT_EQ(a.afm.interaction.hamaker, b.afm.interaction.hamaker);
  EXPECT_EQ(*a.afm.cantilever.kz, 8.0);
  EXPECT_NEAR(a.afm.cantilever.tilt, b.afm.cantilever.tilt, 1e-15);
  EXPECT_EQ(a.afm.cantilever.length, b.afm.cantilever.length);
  EXPECT_EQ(*a.afm.cantilever.yield_strength, *b.afm.cantilever.yield_strength);
  EXPECT_EQ(a.afm.sensor.sensitivity, 34.4e-9);
  EXPECT_EQ(a.afm.sensor.electronic_noise, b.afm.sensor.electronic_noise);
  EXPECT_EQ(a.profile.depth, b.profile.depth);
  EXPECT_EQ(a.profile.approach_time, b.profile.approach_time);
  EXPECT_EQ(a.position_scale, 1e-6);
  EXPECT_EQ(a.force_scale, b.force_scale);
  EXPECT_EQ(a.passivity, b.passivity);
  EXPECT_EQ(a.session.rate_hz, 1000.0);
  EXPECT_EQ(a.max_substep, b.max_substep);
  EXPECT_EQ(file.touch_xy.travel, built.touch_xy.travel);
  EXPECT_EQ(file.touch_xy.offset, built.touch_xy.offset);
  EXPECT_EQ(file.render.width, built.render.width);
}

TEST(ExperimentConfig, ValuesOverrideTheDefaults) {
  const ExperimentConfig c = parse_config(
      "[tip]\nradius = 10e-9\n[control]\nalpha_p = 1e-7\narchitecture = \"position-position\"\n"
      "[loop]\nrate_hz = 2000\nseed = 7\n[cantilever]\ntilt_deg = 10\n[surface]\nobjects = \"scene.toml\"\n",
      "t.toml");
  EXPECT_EQ(c.stack.objects_file, "scene.toml");
  EXPECT_EQ(c.stack.afm.interaction.contact.radius, 10e-9);
  EXPECT_EQ(c.stack.position_scale, 1e-7);
  EXPECT_EQ(c.stack.architecture, control::Architecture::kPositionPosition);
  EXPECT_EQ(c.stack.session.rate_hz, 2000.0);
  EXPECT_EQ(c.stack.afm.seed, 7u);
  EXPECT_NEAR(c.stack.afm.cantilever.tilt, 10.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(c.source, "t.toml");
}

TEST(ExperimentConfig, MistakesNameTheFileTheKeyAndTheLine) {
  std::string e = error_of("[tip]\nradius = 30e-9\nraduis = 1\n");
  EXPECT_NE(e.find("test.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("tip.raduis"), std::string::npos) << e;
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  e = error_of("[tipp]\nradius = 1\n");
  EXPECT_NE(e.find("unknown table 'tipp'"), std::string::npos) << e;
  e = error_of("[tip]\nradius = \"thirty\"\n");
  EXPECT_NE(e.find("tip.radius must be a number"), std::string::npos) << e;
  e = error_of("[loop]\nseed = 1.5\n");
  EXPECT_NE(e.find("loop.seed must be an integer"), std::string::npos) << e;
  e = error_of("[control]\nalpha_p = \n");
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  e = error_of("[surface]\nstart = \"left\"\n");
  EXPECT_NE(e.find("surface.start"), std::string::npos) << e;
  e = error_of("[control]\narchitecture = \"force-force\"\n");
  EXPECT_NE(e.find("control.architecture"), std::string::npos) << e;
  EXPECT_THROW((void)load_config("/nonexistent/paper.toml"), FileError);
}

}  // namespace telenano::experiment
