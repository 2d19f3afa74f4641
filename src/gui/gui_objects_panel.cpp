// The Objects panel: the scene's spheres and rods in a list, the selected
// one moved, sent to the tip or deleted, new ones added, the scene saved as
// a scene file. Each edit rebuilds the stack with the new scene (apply), so
// the slave and the view always hold the objects the panel shows.
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "gui_widgets.hpp"
#include "telenano/core/error.hpp"
#include "telenano/gui/gui_app.hpp"
#include "telenano/physics/materials.hpp"
#include "telenano/viewer/object_glyphs.hpp"

namespace telenano::gui {
namespace {

// A length in nm, edited in place; returns true when Enter changed it.
bool input_nm(const char* label, double& si) {
  double nm = 1e9 * si;
  if (!ImGui::InputDouble(label, &nm, 0.0, 0.0, "%.1f", ImGuiInputTextFlags_EnterReturnsTrue)) return false;
  si = 1e-9 * nm;
  return true;
}

bool object_material_combo(const char* label, std::string& value) {
  bool changed = false;
  if (ImGui::BeginCombo(label, value.c_str())) {
    for (const physics::Material& m : physics::materials()) {
      const std::string name(m.name);
      if (ImGui::Selectable(name.c_str(), value == name)) {
        changed = value != name;
        value = name;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

}  // namespace

bool GuiApp::apply_objects(const objects::Scene& scene) {
  GuiSettings s = settings_;
  s.stack.objects_file.clear();
  s.stack.objects = scene;
  const std::optional<std::size_t> keep = object_editor_.selected();
  if (!apply(s)) {
    if (session_ != nullptr) object_editor_.reset(session_->objects());
    show_objects();
    return false;
  }
  object_editor_.select(keep);
  show_objects();
  return true;
}

bool GuiApp::save_objects(const std::string& path) {
  try {
    object_editor_.save(path);
    return true;
  } catch (const Error& e) {
    error_ = e.what();
  }
  return false;
}

// Each object's centre appended to its path when it has moved 0.5 nm or more
// since the path's last point; a path keeps its newest 4096 points.
void GuiApp::extend_paths(const objects::Scene& now) {
  constexpr double kStep = 0.5e-9;        // [m]
  constexpr std::size_t kLongest = 4096;  // points per path
  std::vector<Vec3> centres;
  for (const objects::Sphere& sp : now.spheres) centres.push_back(sp.centre_S);
  for (const objects::Rod& r : now.rods) centres.push_back(0.5 * (r.end0_S + r.end1_S));
  object_paths_.resize(centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i) {
    std::vector<Vec3>& path = object_paths_[i];
    if (!path.empty() && (centres[i] - path.back()).norm() < kStep) continue;
    if (path.size() >= kLongest) path.erase(path.begin(), path.begin() + kLongest / 2);
    path.push_back(centres[i]);
  }
}

// The session's objects as the view draws them: the picture's (the objects
// as last imaged) when the session rescans, else, or with "Show the live
// objects", the slave's as the feed gives them. None over the Tip panel's
// reconstruction, an image of the bare surface.
void GuiApp::show_objects() {
  if (show_eroded_) {
    scene_.objects.clear();
    scene_.object_paths.clear();
    return;
  }
  // The panel's scene, which holds the session's objects as last taken: the
  // view and the panel show the same moment (a second take could be newer).
  const std::vector<viewer::ObjectGlyph> live =
      session_ != nullptr ? viewer::object_glyphs(object_editor_.scene()) : std::vector<viewer::ObjectGlyph>{};
  const GuiRescans* r = show_live_ ? nullptr : rescans();
  const bool picture = r != nullptr;  // picture_shown()
  scene_.objects = picture ? viewer::object_glyphs(r->picture().scene()) : live;
  // The selected object, and the one the tip pushes, in the highlight colour;
  // in the picture, its image: the glyph nearest it, within 20 radii (the
  // distance the picture pairs a found sphere with a known one over).
  const std::optional<std::size_t> sel = object_editor_.selected();
  const long pushed = session_ != nullptr ? session_->pushed_object() : -1;
  for (std::size_t i = 0; i < live.size(); ++i) {
    if (!((sel && *sel == i) || static_cast<long>(i) == pushed)) continue;
    if (!picture) {
      scene_.objects[i].highlighted = true;
      continue;
    }
    const Vec3 c = 0.5 * (live[i].a_S + live[i].b_S);
    double best = 20.0 * live[i].radius;
    std::optional<std::size_t> pick;
    for (std::size_t j = 0; j < scene_.objects.size(); ++j) {
      const double d = (0.5 * (scene_.objects[j].a_S + scene_.objects[j].b_S) - c).head<2>().norm();
      if (d <= best) {
        best = d;
        pick = j;
      }
    }
    if (pick) scene_.objects[*pick].highlighted = true;
  }
  // The paths are the live objects': shown with them.
  scene_.object_paths = show_paths_ && !picture ? object_paths_ : std::vector<std::vector<Vec3>>{};
}

void GuiApp::panel_objects() {
  ObjectEditor& ed = object_editor_;
  ImGui::TextDisabled("%zu objects (%zu spheres, %zu rods)", ed.count(), ed.scene().spheres.size(),
                      ed.scene().rods.size());
  if (ImGui::BeginListBox("##objects", ImVec2(-1.0f, 5.0f * ImGui::GetTextLineHeightWithSpacing()))) {
    for (std::size_t i = 0; i < ed.count(); ++i) {
      const bool selected = ed.selected() == i;
      if (ImGui::Selectable(fmt::format("{}##object{}", ed.describe(i), i).c_str(), selected)) {
        ed.select(selected ? std::nullopt : std::optional<std::size_t>(i));
        show_objects();
      }
    }
    ImGui::EndListBox();
  }
  if (external()) {
    ImGui::TextDisabled("the slave station's objects");
    return;
  }
  if (const std::optional<Vec3> c = ed.selected_centre()) {
    double x = c->x(), y = c->y();
    const bool moved_x = input_nm("x [nm]", x);
    const bool moved_y = input_nm("y [nm]", y);
    if ((moved_x || moved_y) && ed.move_selected_to(x, y)) apply_objects(ed.scene());
    if (ImGui::Button("To the tip")) {
      if (ed.move_selected_to(scene_.tip.p_ST.x(), scene_.tip.p_ST.y())) apply_objects(ed.scene());
    }
    ImGui::SameLine();
    if (ImGui::Button("Delete") && ed.remove_selected()) apply_objects(ed.scene());
  }
  ImGui::Separator();
  panel_object_add();
  ImGui::Separator();
  ImGui::InputText("scene file", &objects_path_);
  if (ImGui::Button("Save scene")) save_objects(objects_path_);
}

void GuiApp::panel_object_add() {
  input_nm("add at x [nm]", object_place_.x());
  input_nm("add at y [nm]", object_place_.y());
  if (ImGui::SmallButton("Here: the tip's x, y")) object_place_.head<2>() = scene_.tip.p_ST.head<2>();
  object_material_combo("sphere material", object_material_);
  input_nm("sphere radius [nm]", object_radius_);
  if (ImGui::Button("Add sphere")) {
    object_editor_.add_sphere(object_place_.x(), object_place_.y(), object_radius_, object_material_);
    apply_objects(object_editor_.scene());
  }
  object_material_combo("rod material", rod_material_);
  input_nm("rod radius [nm]", rod_radius_);
  input_nm("rod length [nm]", rod_length_);
  double deg = rod_angle_ * 180.0 / std::numbers::pi;
  if (ImGui::InputDouble("rod angle [deg]", &deg, 0.0, 0.0, "%.1f", ImGuiInputTextFlags_EnterReturnsTrue))
    rod_angle_ = deg * std::numbers::pi / 180.0;
  if (ImGui::Button("Add rod")) {
    object_editor_.add_rod(object_place_.x(), object_place_.y(), rod_length_, rod_angle_, rod_radius_, rod_material_);
    apply_objects(object_editor_.scene());
  }
}

}  // namespace telenano::gui
