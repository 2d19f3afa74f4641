// The GUI's list of rescans (docs/gui.md, "Rescans in the GUI"): taken from
// the session's rescans as they finish and kept by the GUI, so that a
// rebuild of its own stack keeps them (listed as the earlier stack's), and
// what the Rescan panel says of them and of the one under way.
#include <algorithm>
#include <string>

#include <fmt/format.h>
#include <imgui.h>

#include "gui_widgets.hpp"
#include "telenano/gui/gui_app.hpp"

namespace telenano::gui {

std::string rescan_line(const GuiRescanRecord& r, std::size_t running_stack) {
  const std::string stack = r.stack < running_stack ? fmt::format(" (stack {}, rebuilt since)", r.stack) : "";
  if (!r.done()) return fmt::format("{} {}{}: {}", r.index, r.reason, stack, r.status);
  return fmt::format("{} {}{} at {:.1f} s, {:.1f} s: {} found, {} moved", r.index, r.reason, stack, r.t_start,
                     r.seconds, r.update.detected, r.update.moved);
}

void GuiApp::take_rescans(GuiRescans& r) {
  const std::size_t n = r.count();
  if (n <= rescans_taken_) return;
  const std::size_t first = rescan_list_.size();
  r.append_since(rescans_taken_, rescan_list_);
  for (std::size_t i = first; i < rescan_list_.size(); ++i) rescan_list_[i].stack = rescan_stack_;
  rescans_taken_ = n;
}

const surface::HeightMap* GuiApp::newest_rescan_image() const noexcept {
  for (auto it = rescan_list_.rbegin(); it != rescan_list_.rend() && it->stack == rescan_stack_; ++it)
    if (it->done() && it->height != nullptr) return it->height.get();
  return nullptr;
}

std::optional<imaging::ScanWindow> GuiApp::newest_rescan_window() const noexcept {
  for (auto it = rescan_list_.rbegin(); it != rescan_list_.rend() && it->stack == rescan_stack_; ++it)
    if (it->done() && it->height != nullptr) return it->window;
  return std::nullopt;
}

// What the rescans are doing, and the list of those finished.
void GuiApp::rescan_status(const GuiRescans& r) {
  const GuiRescanActivity a = r.activity();
  const double t = session_->session().latest().t;
  if (!a.holding) {
    ImGui::TextDisabled("not rescanning");
  } else if (a.scanning) {
    ImGui::TextColored(kRed, "rescanning (%s): %.1f s of the hold left", a.reason.c_str(),
                       std::max(0.0, a.ends_at - t));
  } else {
    ImGui::TextColored(kRed, "holding the operator for a rescan");
  }
  if (rescan_list_.empty()) return;
  if (ImGui::BeginListBox("##rescans", ImVec2(-1.0f, 4.0f * ImGui::GetTextLineHeightWithSpacing()))) {
    for (auto it = rescan_list_.rbegin(); it != rescan_list_.rend(); ++it) {
      const std::string line = rescan_line(*it, rescan_stack_);
      if (it->done()) {
        ImGui::TextUnformatted(line.c_str());
      } else {
        ImGui::TextColored(kRed, "%s", line.c_str());  // refused or unanswered
      }
    }
    ImGui::EndListBox();
  }
}

}  // namespace telenano::gui
