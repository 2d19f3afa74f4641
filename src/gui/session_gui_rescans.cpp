#include "session_gui_rescans.hpp"

namespace telenano::gui {

GuiRescanActivity SessionGuiRescans::activity() const {
  GuiRescanActivity a;
  a.holding = rescans_.busy();
  const std::vector<runtime::Rescan>& list = rescans_.rescanner().rescans();
  if (!a.holding || list.empty()) return a;
  // The driver images at once and holds for the scan's length: the last
  // rescan is the one held for while its length has not passed.
  const runtime::Rescan& last = list.back();
  a.scanning = session_.latest().t < last.t_start + last.seconds;
  if (!a.scanning) return a;
  a.reason = last.reason;
  a.window = last.window;
  a.ends_at = last.t_start + last.seconds;
  return a;
}

void SessionGuiRescans::append_since(std::size_t first, std::vector<GuiRescanRecord>& out) const {
  const std::vector<runtime::Rescan>& list = rescans_.rescanner().rescans();
  for (std::size_t i = first; i < list.size(); ++i) {
    const runtime::Rescan& r = list[i];
    GuiRescanRecord g;
    g.index = r.index;
    g.reason = r.reason;
    g.status = "done";  // in process every request is imaged
    g.window = r.window;
    g.t_start = r.t_start;
    g.seconds = r.seconds;
    g.xres = r.height.xres;
    g.yres = r.height.yres;
    g.update = r.update;
    g.height = std::make_shared<const surface::HeightMap>(r.height);
    out.push_back(std::move(g));
  }
}

}  // namespace telenano::gui
