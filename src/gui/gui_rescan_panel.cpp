// The Rescan panel and the picture in the view (docs/gui.md, "Rescans in the
// GUI"): rescans around the tip, around the pushed object or over a
// rectangle dragged in the 2-D view; after every push and every N s on a
// reference; the view showing the picture (the substrate and objects as last
// imaged) and the age of each of its cells.
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <imgui.h>

#include "gui_widgets.hpp"
#include "telenano/core/error.hpp"
#include "telenano/gui/gui_app.hpp"

namespace telenano::gui {
namespace {

// The pixels of `map` whose centres lie in the box [x0, x1] x [y0, y1] of
// S [m], one more around for the bilinear texels at its edge.
deformation::PixelRect pixels_in(const surface::HeightMap& map, double x0, double y0, double x1, double y1) {
  const auto index = [](double v, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(n - 1)));
  };
  const double ny = static_cast<double>(map.yres);
  const std::size_t c0 = index(std::floor(x0 / map.dx() - 0.5) - 1.0, map.xres);
  const std::size_t c1 = index(std::ceil(x1 / map.dx() - 0.5) + 1.0, map.xres);
  // y_of_row(r) = (yres - r - 0.5) dy: the top of the box is the first row.
  const std::size_t r0 = index(std::floor(ny - 0.5 - y1 / map.dy()) - 1.0, map.yres);
  const std::size_t r1 = index(std::ceil(ny - 0.5 - y0 / map.dy()) + 1.0, map.yres);
  return {r0, c0, r1 - r0 + 1, c1 - c0 + 1};
}

}  // namespace

bool GuiApp::request_rescan(const imaging::ScanWindow& window, const std::string& reason) {
  GuiRescans* r = rescans();
  if (r == nullptr) {
    error_ = "this session cannot rescan";
    return false;
  }
  const surface::HeightMap& scan = session_->scan();
  const bool inside = std::isfinite(window.x0) && std::isfinite(window.y0) && window.width > 0.0 &&
                      window.height > 0.0 && window.x0 >= 0.0 && window.y0 >= 0.0 &&
                      window.x0 + window.width <= scan.xreal * (1.0 + 1e-12) &&
                      window.y0 + window.height <= scan.yreal * (1.0 + 1e-12);
  if (!inside) {
    error_ = fmt::format("rescan window {:.1f}, {:.1f} nm, {:.1f} x {:.1f} nm: must lie on the scan", 1e9 * window.x0,
                         1e9 * window.y0, 1e9 * window.width, 1e9 * window.height);
    return false;
  }
  r->request(window, reason);
  return true;
}

bool GuiApp::rescan_around_tip() {
  GuiRescans* r = rescans();
  if (r == nullptr) return request_rescan({}, "tip");
  const Vec3 p = session_->session().latest().sensed.p_ST;
  return request_rescan(r->window_around(p.x(), p.y()), "tip");
}

bool GuiApp::rescan_around_pushed() {
  GuiRescans* r = rescans();
  if (r == nullptr) return request_rescan({}, "pushed object");
  // The live objects, in the order the feed numbers them: spheres, then rods.
  const long pushed = session_->pushed_object();
  const objects::Scene& now = object_editor_.scene();
  const auto n = static_cast<std::size_t>(std::max(pushed, 0L));
  if (pushed < 0 || n >= now.spheres.size() + now.rods.size()) {
    error_ = "no object has moved yet";
    return false;
  }
  const Vec3 c = n < now.spheres.size()
                     ? now.spheres[n].centre_S
                     : 0.5 * (now.rods[n - now.spheres.size()].end0_S + now.rods[n - now.spheres.size()].end1_S);
  return request_rescan(r->window_around(c.x(), c.y()), fmt::format("object {}", n + 1));
}

void GuiApp::arm_rectangle() noexcept {
  rect_armed_ = true;
  rect_dragging_ = false;
  scene_.view = viewer::ViewMode::kImage2d;  // the rectangle is chosen on the image
}

std::optional<Vec3> GuiApp::view_point_S(double x, double y) const {
  if (!renderer_.has_surface()) return std::nullopt;
  const ViewRect v = view_rect(width_, height_);
  // The overlay's transform: the view's size in display pixels.
  const viewer::ViewTransform t = renderer_.view(scene_, static_cast<int>(v.w), static_cast<int>(v.h));
  const std::optional<Vec3> g = t.unproject(x - v.x, y - v.y);
  if (!g) return std::nullopt;
  return renderer_.frame().to_S(*g);
}

bool GuiApp::set_rescan_settings(const runtime::RescanSettings& settings) {
  try {
    if (GuiRescans* r = rescans()) r->set_settings(settings);
    rescan_settings_ = settings;
    return true;
  } catch (const Error& e) {
    error_ = e.what();
  }
  return false;
}

bool GuiApp::set_rescan_policy(const runtime::RescanPolicy& policy) {
  try {
    if (GuiRescans* r = rescans()) r->set_policy(policy);
    rescan_policy_ = policy;
    return true;
  } catch (const Error& e) {
    error_ = e.what();
  }
  return false;
}

void GuiApp::set_show_live_objects(bool live) {
  show_live_ = live;
  show_objects();
}

// A left drag in the view while armed: from the press to the release, the
// corners mapped through the view's transform into S. Returns whether the
// drag is the rectangle's (the device is not moved by it).
bool GuiApp::handle_rectangle(const GuiInput& in) {
  if (!rect_armed_) return false;
  if (in.left) {
    if (!rect_dragging_ && !in.over_view) return true;  // pressed over a panel: not the view's
    if (const std::optional<Vec3> p = view_point_S(in.mouse_x, in.mouse_y)) {
      if (!rect_dragging_) rect_from_ = *p;
      rect_to_ = *p;
      rect_dragging_ = true;
    }
    return true;
  }
  if (!rect_dragging_) return true;
  rect_dragging_ = rect_armed_ = false;
  // Cut to the scan; at least two of its pixels each way.
  const surface::HeightMap& scan = session_->scan();
  const double x0 = std::clamp(std::min(rect_from_.x(), rect_to_.x()), 0.0, scan.xreal);
  const double x1 = std::clamp(std::max(rect_from_.x(), rect_to_.x()), 0.0, scan.xreal);
  const double y0 = std::clamp(std::min(rect_from_.y(), rect_to_.y()), 0.0, scan.yreal);
  const double y1 = std::clamp(std::max(rect_from_.y(), rect_to_.y()), 0.0, scan.yreal);
  if (x1 - x0 < 2.0 * scan.dx() || y1 - y0 < 2.0 * scan.dy()) {
    error_ = "the rectangle is smaller than two pixels of the scan: drag a larger one";
    return true;
  }
  request_rescan({x0, y0, x1 - x0, y1 - y0}, "rectangle");
  return true;
}

// The renderer's heights in `rect`: the picture's substrate with the dents
// the display deformer holds (its deformed scan less the scan), or the
// deformed scan itself when the session has no picture. Nothing while the
// view shows the Tip panel's reconstruction (its way back uploads it all).
void GuiApp::upload_shown(const deformation::PixelRect& rect) {
  if (show_eroded_) return;
  const surface::HeightMap& dented = display_deformer_->deformed();
  const GuiRescans* r = rescans();
  const surface::HeightMap* pic = r != nullptr ? &r->picture().substrate() : nullptr;
  if (pic == nullptr || pic->xres != dented.xres || pic->yres != dented.yres || shown_.xres != dented.xres ||
      shown_.yres != dented.yres) {
    renderer_.update_patch(dented, rect);
    return;
  }
  const surface::HeightMap& scan = session_->scan();
  for (std::size_t i = rect.row0; i < rect.row0 + rect.rows; ++i)
    for (std::size_t j = rect.col0; j < rect.col0 + rect.cols; ++j)
      shown_.set(i, j, dented.at(i, j) + (pic->at(i, j) - scan.at(i, j)));
  renderer_.update_patch(shown_, rect);
}

void GuiApp::show_age_grid() {
  viewer::AgeGrid& g = scene_.age;
  const GuiRescans* r = rescans();
  if (r == nullptr || !show_age_) {
    g.cells_x = g.cells_y = 0;
    return;
  }
  const imaging::Picture& p = r->picture();
  const double t = session_->session().latest().t;
  g.cells_x = p.cells_x();
  g.cells_y = p.cells_y();
  g.stale.resize(g.cells_x * g.cells_y);
  g.age.resize(g.cells_x * g.cells_y);
  for (std::size_t row = 0; row < g.cells_y; ++row) {
    for (std::size_t col = 0; col < g.cells_x; ++col) {
      g.stale[row * g.cells_x + col] = p.stale(row, col) ? 1 : 0;
      g.age[row * g.cells_x + col] = static_cast<float>(std::max(0.0, t - p.imaged_at(row, col)));
    }
  }
  g.darken_after = darken_after_;
}

// Once a frame: the rescans' choreography, the picture's new windows into
// the view, its objects, its age, the outlines.
void GuiApp::follow_rescans() {
  scene_.rects.clear();
  GuiRescans* r = rescans();
  if (r == nullptr) {
    scene_.age = {};
    return;
  }
  try {
    r->poll();
  } catch (const Error& e) {
    error_ = e.what();
  }
  take_rescans(*r);
  const imaging::Picture& pic = r->picture();
  const std::vector<GuiRescanRecord>& list = rescan_list_;
  if (pic.version() != picture_version_) {
    picture_version_ = pic.version();
    // The windows imaged since the last look, as one rectangle.
    double x0 = pic.substrate().xreal, y0 = pic.substrate().yreal, x1 = 0.0, y1 = 0.0;
    for (std::size_t i = std::min(rescans_shown_, list.size()); i < list.size(); ++i) {
      if (!list[i].done()) continue;
      const imaging::ScanWindow& w = list[i].window;
      x0 = std::min(x0, w.x0);
      y0 = std::min(y0, w.y0);
      x1 = std::max(x1, w.x0 + w.width);
      y1 = std::max(y1, w.y0 + w.height);
    }
    rescans_shown_ = list.size();
    if (x1 <= x0 || y1 <= y0) {  // no new window: the whole picture
      x0 = y0 = 0.0;
      x1 = pic.substrate().xreal;
      y1 = pic.substrate().yreal;
    }
    upload_shown(pixels_in(shown_.xres > 0 ? shown_ : pic.substrate(), x0, y0, x1, y1));
    show_objects();
  }
  show_age_grid();
  if (rect_dragging_)
    scene_.rects.push_back({rect_from_.x(), rect_from_.y(), rect_to_.x(), rect_to_.y(), {90, 200, 255}});
  // The rescan the operator is held for, while it runs.
  if (const GuiRescanActivity a = r->activity(); a.scanning)
    scene_.rects.push_back(
        {a.window.x0, a.window.y0, a.window.x0 + a.window.width, a.window.y0 + a.window.height, {255, 170, 60}});
}

void GuiApp::panel_rescan() {
  if (ImGui::Button("Rescan around the tip")) rescan_around_tip();
  if (ImGui::Button("Rescan around the pushed object")) rescan_around_pushed();
  if (ImGui::Button(rect_armed_ ? "Cancel the rectangle" : "Rescan a rectangle")) {
    if (rect_armed_) {
      rect_armed_ = rect_dragging_ = false;
    } else {
      arm_rectangle();
    }
  }
  if (rect_armed_) ImGui::TextDisabled("left drag in the 2-D view: the window");
  runtime::RescanSettings s = rescan_settings_;
  int px = static_cast<int>(s.px);
  bool changed = ImGui::InputInt("pixels per side", &px, 0, 0, ImGuiInputTextFlags_EnterReturnsTrue);
  s.px = static_cast<std::size_t>(std::max(px, 0));
  changed |= input_scaled("window [nm]", s.size, 1e9, "%.1f");
  changed |= input_scaled("line rate [Hz]", s.line_rate, 1.0, "%.2f");
  changed |= input_scaled("fade after the hold [s]", s.fade, 1.0, "%.2f");
  if (changed) set_rescan_settings(s);
  ImGui::TextDisabled("about %.1f s a rescan, %.2f nm a pixel", static_cast<double>(s.px) / s.line_rate,
                      1e9 * s.size / static_cast<double>(std::max<std::size_t>(s.px, 1)));
  panel_rescan_policy();
  bool live = show_live_;
  if (ImGui::Checkbox("Show the live objects", &live)) set_show_live_objects(live);
  ImGui::Checkbox("Show the age", &show_age_);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90.0f);
  ImGui::InputDouble("darken over [s]", &darken_after_, 0.0, 0.0, "%.0f");
  darken_after_ = std::max(darken_after_, 0.0);
  if (const GuiRescans* r = rescans()) rescan_status(*r);
}

void GuiApp::panel_rescan_policy() {
  runtime::RescanPolicy p = rescan_policy_;
  bool changed = ImGui::Checkbox("Rescan after every push", &p.after_push);
  changed |= input_scaled("every [s] (0: never)", p.every, 1.0, "%.1f");
  changed |= input_scaled("reference x [nm]", p.reference.x(), 1e9, "%.1f");
  changed |= input_scaled("reference y [nm]", p.reference.y(), 1e9, "%.1f");
  if (ImGui::SmallButton("Reference here: the tip's x, y")) {
    p.reference.head<2>() = session_->session().latest().sensed.p_ST.head<2>();
    changed = true;
  }
  // The feed-forward needs the reference rescans that measure the drift.
  ImGui::BeginDisabled(p.every <= 0.0);
  changed |= ImGui::Checkbox("Compensate drift", &p.compensate_drift);
  ImGui::EndDisabled();
  if (p.every <= 0.0) p.compensate_drift = false;
  if (changed) set_rescan_policy(p);
  // The drift the reference rescans measured (from the first of them on,
  // compensated or not), in nm/min as an instrument's drift is quoted.
  if (const GuiRescans* r = rescans(); r != nullptr && r->drift().size() > 0) {
    const Vec3 v = 60e9 * r->drift().velocity();
    ImGui::TextDisabled("drift %.2f %.2f %.2f nm/min (x y z), %zu measurements", v.x(), v.y(), v.z(),
                        r->drift().size());
  }
}

}  // namespace telenano::gui
