// The GUI window's options, shared by `telenano gui` and `telenano master --gui`.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "parse_values.hpp"
#include "telenano/core/error.hpp"
#include "telenano/gui/gui_window.hpp"
#include "telenano/viewer/palette.hpp"

namespace telenano::app {

struct WindowOptions {
  std::string view = "3d";
  std::string palette = "gold";
  std::string size = "1400x900";  // WxH [px]
  std::string screenshot;         // PNG of the last frame, or empty
};

// --view, --palette, --size and --screenshot; `note` ends each help text
// (for example " (with --gui)").
inline void add_window_options(CLI::App& cmd, WindowOptions& o, const std::string& note = "") {
  cmd.add_option("--view", o.view, "View at the start: 3d or 2d" + note)->capture_default_str();
  cmd.add_option("--palette", o.palette, "Palette: gray, gold, afmhot, viridis" + note)->capture_default_str();
  cmd.add_option("--size", o.size, "Window size WxH [px]" + note)->capture_default_str();
  cmd.add_option("--screenshot", o.screenshot, "Write the last frame to this PNG before closing" + note);
}

// Throws InvalidParameter naming the flag before any window opens or any
// station is reached.
inline void check_window_options(const WindowOptions& o) {
  if (o.view != "3d" && o.view != "2d") throw InvalidParameter("--view", o.view, "must be 3d or 2d");
  viewer::palette_by_name(o.palette);
  parse_numbers<2>("--size", o.size, 'x', "must be WxH in pixels, e.g. 1400x900");
}

// The window's size, screenshot, view and palette from the options.
inline void apply_window_options(const WindowOptions& o, gui::GuiWindowOptions& w) {
  const auto [width, height] = parse_numbers<2>("--size", o.size, 'x', "must be WxH in pixels, e.g. 1400x900");
  w.width = static_cast<int>(width);
  w.height = static_cast<int>(height);
  w.screenshot = o.screenshot;
  w.view_2d = o.view == "2d";
  w.palette = o.palette;
}

}  // namespace telenano::app
