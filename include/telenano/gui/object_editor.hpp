// The Objects panel's model: the scene being edited (spheres and rods in S
// [m]), which object is selected, and the scene file it is saved to. No
// ImGui here, so the tests drive it directly; the panel
// (gui_objects_panel.cpp) draws it and GuiApp::apply_objects() puts the
// edited scene into the running stack. Setup-time code (allocates).
//
// Objects are numbered as the scene files' messages count them: the spheres
// first (0 .. spheres - 1), then the rods.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "telenano/objects/scene.hpp"

namespace telenano::gui {

class ObjectEditor {
 public:
  // Starts over from `scene` (the stack's, as it rests on the scan); nothing selected.
  void reset(const objects::Scene& scene);
  const objects::Scene& scene() const noexcept { return scene_; }
  std::size_t count() const noexcept { return scene_.size(); }

  // Adds a sphere centred at (x, y) [m] and selects it.
  void add_sphere(double x, double y, double radius, const std::string& material);
  // Adds a rod of `length` [m] centred at (x, y) along the angle [rad] from +x, and selects it.
  void add_rod(double x, double y, double length, double angle, double radius, const std::string& material);

  // The selection (an object number, see above), or none.
  std::optional<std::size_t> selected() const noexcept { return selected_; }
  // Selects object `index`; out of range: nothing selected.
  void select(std::optional<std::size_t> index) noexcept;
  // The selected object's centre in x and y [m] (a rod's mid-point; a rod
  // joined to others, its tube's chord mid-point); nothing when none is selected.
  std::optional<Vec3> selected_centre() const noexcept;
  // Moves the selected object so that its centre is at (x, y) [m] (a rod keeps its
  // direction and length; a rod joined to others moves with its whole tube).
  // False when nothing is selected or x, y is not finite.
  bool move_selected_to(double x, double y) noexcept;
  // Deletes the selected object (a joined rod: its whole tube); the selection
  // moves to none. False when none was selected.
  bool remove_selected();

  // "sphere 2 of 3, gold, r 25.0 nm at (1000.0, 1200.0) nm": one line of the panel's list.
  std::string describe(std::size_t index) const;

  // Writes the scene as a scene file (objects::write_scene: a failed write
  // leaves the old file whole). Throws FileError.
  void save(const std::filesystem::path& path) const;

 private:
  objects::Scene scene_;
  std::optional<std::size_t> selected_;
};

}  // namespace telenano::gui
