// The GUI's window: GLFW with an OpenGL 3.3 core context, Dear ImGui's GLFW
// and OpenGL 3 backends (io.IniFilename = nullptr: no imgui.ini is written),
// and the GuiApp drawn into it every frame. Needs a display (an X server;
// `xvfb-run -a -s "-screen 0 1400x900x24"` gives one without a screen).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "telenano/gui/gui_experiment.hpp"
#include "telenano/gui/gui_session.hpp"
#include "telenano/gui/gui_settings.hpp"

namespace telenano::gui {

struct GuiWindowOptions {
  int width = 1400, height = 900;               // initial window size [px]
  double seconds = 0.0;                         // close by itself after this long [s] (after `experiment` has ended,
                                                // when one is started); 0: when the user closes it
  std::string screenshot;                       // before closing, write the last frame to this PNG ("" : none)
  bool view_2d = false;                         // start in the 2-D view
  std::string palette = "gold";                 // palette at the start (palette.hpp names)
  std::vector<experiment::Runner> experiments;  // the Experiments panel's choice (GuiOptions::experiments)
  std::string experiment;                       // run this one at the start ("" : none)
  std::string experiment_config;                // its TOML file ("" : the paper's values)
  std::string experiment_out;                   // its output folder
  GuiSession* external_session = nullptr;       // GuiOptions::external_session
  // Polled once a frame: true closes the window as if the user had (after the
  // screenshot, when one is asked for). Empty: only the user or `seconds`.
  std::function<bool()> should_close;
};

// What the window showed before it closed.
struct GuiWindowSummary {
  std::uint64_t frames = 0;       // frames drawn
  std::uint64_t dents_shown = 0;  // the session's deformation events replayed in the view
  std::string error;              // the GUI's last error message ("" : none)
};

// Runs the GUI until its window is closed (or `seconds` pass, or
// should_close() says so). Throws Error when no window can be opened (no
// display, no GL 3.3), naming the reason.
GuiWindowSummary run_gui_window(const GuiSettings& settings, const GuiWindowOptions& options = {});

}  // namespace telenano::gui
