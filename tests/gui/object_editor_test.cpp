#include "telenano/gui/object_editor.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "telenano/objects/scene_file.hpp"

namespace telenano::gui {
namespace {

TEST(ObjectEditor, AddsSelectsMovesAndDeletesInTheScenesNumbering) {
  ObjectEditor ed;
  objects::Scene start;
  start.rods.push_back({Vec3(100e-9, 100e-9, 0.0), Vec3(300e-9, 100e-9, 0.0), 1e-9, "cnt"});
  ed.reset(start);
  EXPECT_FALSE(ed.selected());
  ed.add_sphere(500e-9, 600e-9, 25e-9, "gold");
  // Spheres come first: the new sphere is object 0, the rod moves to 1.
  ASSERT_EQ(ed.count(), 2u);
  EXPECT_EQ(ed.selected(), 0u);
  EXPECT_EQ(ed.describe(0), "sphere 1 of 1, gold, r 25.0 nm at (500.0, 600.0) nm");
  EXPECT_EQ(ed.describe(1), "rod 1 of 1, cnt, r 1.0 nm, 200.0 nm long at (200.0, 100.0) nm");

  ed.select(1);
  ASSERT_TRUE(ed.move_selected_to(250e-9, 400e-9));
  const objects::Rod& r = ed.scene().rods[0];
  EXPECT_NEAR(r.end0_S.x(), 150e-9, 1e-18);  // the rod keeps its length and direction
  EXPECT_NEAR(r.end1_S.x(), 350e-9, 1e-18);
  EXPECT_NEAR(r.end0_S.y(), 400e-9, 1e-18);
  EXPECT_NEAR(r.length(), 200e-9, 1e-18);
  EXPECT_FALSE(ed.move_selected_to(std::nan(""), 0.0));

  ed.add_rod(700e-9, 700e-9, 100e-9, std::numbers::pi / 2, 2e-9, "cnt");
  EXPECT_EQ(ed.selected(), 2u);
  EXPECT_NEAR(ed.scene().rods[1].end0_S.y(), 650e-9, 1e-18);  // along +y
  EXPECT_NEAR(ed.scene().rods[1].end1_S.y(), 750e-9, 1e-18);
  ASSERT_EQ(ed.selected_centre().value().x(), 700e-9);

  ed.select(0);
  ASSERT_TRUE(ed.remove_selected());
  EXPECT_TRUE(ed.scene().spheres.empty());
  EXPECT_EQ(ed.scene().rods.size(), 2u);
  EXPECT_FALSE(ed.selected());
  EXPECT_FALSE(ed.remove_selected());
  ed.select(7);  // out of range: nothing
  EXPECT_FALSE(ed.selected());
}

TEST(ObjectEditor, SavesASceneFileThatLoadsBack) {
  ObjectEditor ed;
  ed.add_sphere(1.0e-6, 1.2e-6, 25e-9, "gold");
  ed.add_rod(0.65e-6, 0.5e-6, 0.5e-6, 0.0, 1e-9, "cnt");
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "telenano-object-editor.toml";
  ed.save(p);
  const objects::Scene back = objects::load_scene(p);
  std::filesystem::remove(p);
  ASSERT_EQ(back.spheres.size(), 1u);
  ASSERT_EQ(back.rods.size(), 1u);
  EXPECT_EQ(back.spheres[0].centre_S.x(), 1.0e-6);
  EXPECT_EQ(back.spheres[0].material, "gold");
  EXPECT_NEAR(back.rods[0].end0_S.x(), 0.4e-6, 1e-18);
  EXPECT_NEAR(back.rods[0].end1_S.x(), 0.9e-6, 1e-18);
  EXPECT_EQ(back.rods[0].radius, 1e-9);
}

}  // namespace
}  // namespace telenano::gui
