#include "telenano/gui/gui_settings.hpp"

#include <cmath>

#include "telenano/core/error.hpp"
#include "telenano/physics/materials.hpp"
#include "telenano/slave/simulated_afm.hpp"

namespace telenano::gui {

GuiSettings default_gui_settings() {
  GuiSettings s;
  s.stack.device = "virtual";
  s.stack.profile.name = "hold";
  return s;
}

runtime::StackConfig stack_config(const GuiSettings& s, const std::string& surface_file) {
  runtime::StackConfig c = s.stack;
  if (!surface_file.empty()) {
    c.surface = surface_file;
    c.channel = -1;
  }
  if (s.instrument_from_stack) return c;
  auto table = [](const char* field, const std::string& name) -> const physics::Material& {
    try {
      return physics::material(name);
    } catch (const InvalidParameter& e) {
      throw InvalidParameter(field, name, e.what());
    }
  };
  c.afm.interaction.contact.tip = table("tip_material", s.tip_material).elastic();
  c.afm.interaction.contact.sample = table("sample_material", s.sample_material).elastic();
  if (!(std::isfinite(s.servo_bandwidth_ratio) && s.servo_bandwidth_ratio > 0.0))
    throw InvalidParameter("servo_bandwidth_ratio", s.servo_bandwidth_ratio, "must be finite and > 0");
  if (!(std::isfinite(s.servo_zeta) && s.servo_zeta > 0.0))
    throw InvalidParameter("servo_zeta", s.servo_zeta, "must be finite and > 0");
  c.afm.gains = slave::stage_servo_gains(c.afm.stage, s.servo_bandwidth_ratio, s.servo_zeta);
  return c;
}

}  // namespace telenano::gui
