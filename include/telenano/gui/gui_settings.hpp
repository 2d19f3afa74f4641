// What the GUI's panels edit: the teleoperation stack (surface, device,
// scaling, probe) plus the choices that only the GUI makes in its own terms
// (levelling, materials by name, the stage servo as bandwidth and damping).
// stack_config() turns them into the runtime::StackConfig the session is
// built from. Setup-time code.
#pragma once

#include <string>

#include "telenano/runtime/teleop_stack.hpp"
#include "telenano/viewer/surface_source.hpp"

namespace telenano::gui {

struct GuiSettings {
  runtime::StackConfig stack;                              // surface spec, device, scaling, session rate, AFM
  viewer::Levelling levelling = viewer::Levelling::kNone;  // applied to the scan before the slave touches it
  std::string tip_material = "Si";                         // physics materials table: elastic constants of the tip
  std::string sample_material = "Si";                      // ... and of the sample
  double servo_bandwidth_ratio = 2.0;                      // stage servo closed loop / axis resonance [-], > 0
  double servo_zeta = 0.7;                                 // its damping ratio [-], > 0
  bool instrument_from_stack = false;                      // keep stack's own contact pair and stage gains (a replayed
                                       // experiment: bit for bit), not the materials and servo above
};

// The GUI's start: the virtual device (the mouse), the paper's scaling and
// AFM, the synthetic Fig. 5 tips.
GuiSettings default_gui_settings();

// The stack the settings describe: the materials' E and nu into the
// Maugis-Dugdale pair (radius and work of adhesion as set), the stage gains
// from the servo choice (slave::stage_servo_gains), unless
// instrument_from_stack. `surface_file`, when not
// empty, replaces the surface spec (the levelled scan written out). Throws
// InvalidParameter naming "tip_material", "sample_material",
// "servo_bandwidth_ratio" or "servo_zeta".
runtime::StackConfig stack_config(const GuiSettings& settings, const std::string& surface_file = {});

}  // namespace telenano::gui
