#include "telenano/gui/gui_settings.hpp"

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"
#include "telenano/physics/materials.hpp"
#include "telenano/slave/simulated_afm.hpp"

namespace telenano::gui {
namespace {

TEST(GuiSettings, DefaultsAreTheMouseOnThePapersSetup) {
  const GuiSettings s = default_gui_settings();
  EXPECT_EQ(s.stack.device, "virtual");
  EXPECT_EQ(s.stack.surface, "synthetic:tips");
  EXPECT_DOUBLE_EQ(s.stack.position_scale, 1e-6);
  EXPECT_DOUBLE_EQ(s.stack.afm.interaction.contact.radius, 30e-9);
}

TEST(GuiSettings, MaterialsAndServoChoiceGoIntoTheStack) {
  GuiSettings s = default_gui_settings();
  s.sample_material = "polystyrene";
  s.servo_bandwidth_ratio = 3.0;
  s.servo_zeta = 0.5;
  const runtime::StackConfig c = stack_config(s, "/tmp/levelled.gsf");
  const physics::Material& ps = physics::material("polystyrene");
  EXPECT_DOUBLE_EQ(c.afm.interaction.contact.sample.youngs_modulus, ps.youngs_modulus);
  EXPECT_DOUBLE_EQ(c.afm.interaction.contact.sample.poisson, ps.poisson);
  EXPECT_DOUBLE_EQ(c.afm.interaction.contact.tip.youngs_modulus, physics::material("Si").youngs_modulus);
  const control::PdGains g = slave::stage_servo_gains(c.afm.stage, 3.0, 0.5);
  EXPECT_EQ(c.afm.gains.kp, g.kp);
  EXPECT_EQ(c.afm.gains.kv, g.kv);
  EXPECT_EQ(c.surface, "/tmp/levelled.gsf");
  EXPECT_EQ(c.channel, -1);
}

TEST(GuiSettings, AReplayedExperimentKeepsItsOwnInstrument) {
  GuiSettings s = default_gui_settings();
  s.stack.afm.interaction.contact.sample.youngs_modulus = 3e9;  // not Si: what an experiment's config may hold
  s.stack.afm.gains.kp = Vec3(1234.0, 1234.0, 4321.0);
  s.sample_material = "Si";
  s.tip_material = "cheese";  // not looked at
  s.instrument_from_stack = true;
  const runtime::StackConfig c = stack_config(s);
  EXPECT_EQ(c.afm.interaction.contact.sample.youngs_modulus, 3e9);
  EXPECT_EQ(c.afm.gains.kp, Vec3(1234.0, 1234.0, 4321.0));
  s.instrument_from_stack = false;
  EXPECT_THROW(stack_config(s), InvalidParameter);
}

TEST(GuiSettings, BadChoicesAreNamed) {
  GuiSettings s = default_gui_settings();
  s.tip_material = "cheese";
  try {
    stack_config(s);
    FAIL() << "accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "tip_material");
  }
  s = default_gui_settings();
  s.servo_zeta = 0.0;
  EXPECT_THROW(stack_config(s), InvalidParameter);
}

}  // namespace
}  // namespace telenano::gui
