#include "telenano/gui/object_editor.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "telenano/objects/scene_file.hpp"

namespace telenano::gui {
namespace {

// The joined rods (one bending tube) that rod k is part of: [first, last].
std::pair<std::size_t, std::size_t> tube_of(const std::vector<objects::Rod>& rods, std::size_t k) noexcept {
  std::size_t first = k, last = k;
  while (first > 0 && rods[first].joined) --first;
  while (last + 1 < rods.size() && rods[last + 1].joined) ++last;
  return {first, last};
}

}  // namespace

void ObjectEditor::reset(const objects::Scene& scene) {
  scene_ = scene;
  selected_.reset();
}

void ObjectEditor::add_sphere(double x, double y, double radius, const std::string& material) {
  scene_.spheres.push_back(objects::Sphere{Vec3(x, y, 0.0), radius, material});
  // The new sphere is the last of the spheres, before the rods.
  selected_ = scene_.spheres.size() - 1;
}

void ObjectEditor::add_rod(double x, double y, double length, double angle, double radius,
                           const std::string& material) {
  const Vec3 half(0.5 * length * std::cos(angle), 0.5 * length * std::sin(angle), 0.0);
  const Vec3 c(x, y, 0.0);
  scene_.rods.push_back(objects::Rod{c - half, c + half, radius, material});
  selected_ = scene_.size() - 1;
}

void ObjectEditor::select(std::optional<std::size_t> index) noexcept {
  selected_ = index && *index < scene_.size() ? index : std::nullopt;
}

std::optional<Vec3> ObjectEditor::selected_centre() const noexcept {
  if (!selected_) return std::nullopt;
  const std::size_t i = *selected_, n = scene_.spheres.size();
  if (i < n) return scene_.spheres[i].centre_S;
  const auto [first, last] = tube_of(scene_.rods, i - n);
  return 0.5 * (scene_.rods[first].end0_S + scene_.rods[last].end1_S);
}

bool ObjectEditor::move_selected_to(double x, double y) noexcept {
  if (!selected_ || !std::isfinite(x) || !std::isfinite(y)) return false;
  const std::size_t i = *selected_, n = scene_.spheres.size();
  if (i < n) {
    scene_.spheres[i].centre_S.x() = x;
    scene_.spheres[i].centre_S.y() = y;
    return true;
  }
  // A rod moves with the rods joined to it: the whole tube.
  const auto [first, last] = tube_of(scene_.rods, i - n);
  const Vec3 shift = Vec3(x, y, 0.0) - 0.5 * (scene_.rods[first].end0_S + scene_.rods[last].end1_S);
  for (std::size_t k = first; k <= last; ++k) {
    scene_.rods[k].end0_S.head<2>() += shift.head<2>();
    scene_.rods[k].end1_S.head<2>() += shift.head<2>();
  }
  return true;
}

bool ObjectEditor::remove_selected() {
  if (!selected_) return false;
  const std::size_t i = *selected_, n = scene_.spheres.size();
  if (i < n) {
    scene_.spheres.erase(scene_.spheres.begin() + static_cast<std::ptrdiff_t>(i));
  } else {
    // The whole tube goes, its joined rods with it.
    const auto [first, last] = tube_of(scene_.rods, i - n);
    scene_.rods.erase(scene_.rods.begin() + static_cast<std::ptrdiff_t>(first),
                      scene_.rods.begin() + static_cast<std::ptrdiff_t>(last + 1));
  }
  selected_.reset();
  return true;
}

std::string ObjectEditor::describe(std::size_t index) const {
  const std::size_t n = scene_.spheres.size();
  if (index < n) {
    const objects::Sphere& s = scene_.spheres[index];
    return fmt::format("{}, {}, r {:.1f} nm at ({:.1f}, {:.1f}) nm", objects::object_name("sphere", index, n),
                       s.material, 1e9 * s.radius, 1e9 * s.centre_S.x(), 1e9 * s.centre_S.y());
  }
  if (index >= scene_.size()) return {};
  const objects::Rod& r = scene_.rods[index - n];
  const Vec3 c = 0.5 * (r.end0_S + r.end1_S);
  return fmt::format("{}, {}, r {:.1f} nm, {:.1f} nm long at ({:.1f}, {:.1f}) nm{}",
                     objects::object_name("rod", index - n, scene_.rods.size()), r.material, 1e9 * r.radius,
                     1e9 * r.length(), 1e9 * c.x(), 1e9 * c.y(), r.joined ? ", joined to the rod before" : "");
}

void ObjectEditor::save(const std::filesystem::path& path) const { objects::write_scene(path, scene_); }

}  // namespace telenano::gui
