#include "telenano/objects/scene.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "telenano/core/error.hpp"

namespace telenano::objects {
namespace {

// A flat substrate at z = 0 over 2 um x 2 um, 10 nm pixels.
surface::HeightMap flat() { return surface::make_height_map(200, 200, 2e-6, 2e-6); }

Sphere sphere(double x, double y, double r, const char* material = "gold") {
  Sphere s;
  s.centre_S = Vec3(x, y, 0.0);
  s.radius = r;
  s.material = material;
  return s;
}

Rod rod(double x0, double y0, double x1, double y1, double r) {
  Rod o;
  o.end0_S = Vec3(x0, y0, 0.0);
  o.end1_S = Vec3(x1, y1, 0.0);
  o.radius = r;
  o.material = "cnt";
  return o;
}

// The message of the InvalidParameter that f throws.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InvalidParameter& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

TEST(Scene, ASphereRestsOnAFlatSubstrateAtItsRadius) {
  Scene s;
  s.spheres = {sphere(1e-6, 1e-6, 25e-9)};
  s.rods = {rod(0.4e-6, 0.5e-6, 0.9e-6, 0.5e-6, 1e-9)};
  rest_on(s, flat(), "scene.toml");
  EXPECT_NEAR(s.spheres[0].centre_S.z(), 25e-9, 1e-15);
  EXPECT_NEAR(s.rods[0].end0_S.z(), 1e-9, 1e-15);
  EXPECT_NEAR(s.rods[0].end1_S.z(), 1e-9, 1e-15);
  EXPECT_NEAR(s.rods[0].length(), 0.5e-6, 1e-15);
}

TEST(Scene, ASphereOnAStepRestsOnTheStepsEdge) {
  // A 10 nm step at x = 1 um, the sphere's centre 5 nm short of it on the
  // low side: it rests on the step's edge (the row of samples beside it), at
  // sqrt(R^2 - d^2) above the high side, d the distance to those samples.
  surface::HeightMap m = flat();
  for (std::size_t r = 0; r < m.yres; ++r)
    for (std::size_t c = 100; c < m.xres; ++c) m.set(r, c, 10e-9);
  Scene s;
  const double R = 25e-9, x = 1e-6 - 5e-9;
  s.spheres = {sphere(x, 1.005e-6, R)};
  rest_on(s, m, "scene.toml");
  const double d = m.x_of_col(100) - x;  // to the nearest column of the high side [m]
  EXPECT_NEAR(s.spheres[0].centre_S.z(), 10e-9 + std::sqrt(R * R - d * d), 1e-12);
  EXPECT_GT(s.spheres[0].centre_S.z(), R);  // higher than on the low side alone
}

TEST(Scene, TouchingObjectsAreValidInterpenetratingOnesAreNot) {
  Scene touching;
  touching.spheres = {sphere(1e-6, 1e-6, 25e-9), sphere(1e-6 + 50e-9, 1e-6, 25e-9)};
  EXPECT_NO_THROW(rest_on(touching, flat(), "scene.toml"));
  // Spheres of different radii on a plane touch at a lateral distance of
  // 2 sqrt(r1 r2), less than r1 + r2.
  Scene sizes;
  sizes.spheres = {sphere(1e-6, 1e-6, 40e-9), sphere(1e-6 + 2 * std::sqrt(40e-9 * 10e-9) + 0.1e-9, 1e-6, 10e-9)};
  EXPECT_NO_THROW(rest_on(sizes, flat(), "scene.toml"));

  Scene overlapping;
  overlapping.spheres = {sphere(1e-6, 1e-6, 25e-9), sphere(1e-6 + 40e-9, 1e-6, 25e-9)};
  const std::string e = error_of([&] { rest_on(overlapping, flat(), "scene.toml"); });
  EXPECT_NE(e.find("scene.toml: sphere 1 of 2"), std::string::npos) << e;
  EXPECT_NE(e.find("overlaps sphere 2 of 2"), std::string::npos) << e;

  // A sphere lying across a rod.
  Scene across;
  across.spheres = {sphere(0.6e-6, 0.5e-6, 25e-9)};
  across.rods = {rod(0.4e-6, 0.5e-6, 0.9e-6, 0.5e-6, 1e-9)};
  EXPECT_NE(error_of([&] { rest_on(across, flat(), "s.toml"); }).find("rod 1 of 1"), std::string::npos);
  // Beyond the rod's end its cap counts: 5 nm past it the sphere (centre
  // 24 nm above the rod's axis) is 24.5 nm from the end, under the 26 nm of
  // both radii; 30 nm past it, 38.4 nm.
  across.spheres[0].centre_S.x() = 0.9e-6 + 5e-9;
  EXPECT_NE(error_of([&] { rest_on(across, flat(), "s.toml"); }).find("overlaps"), std::string::npos);
  across.spheres[0].centre_S.x() = 0.9e-6 + 30e-9;
  EXPECT_NO_THROW(rest_on(across, flat(), "s.toml"));
  // Two crossing rods.
  Scene crossing;
  crossing.rods = {rod(0.4e-6, 0.5e-6, 0.9e-6, 0.5e-6, 1e-9), rod(0.6e-6, 0.3e-6, 0.6e-6, 0.8e-6, 1e-9)};
  EXPECT_NE(error_of([&] { rest_on(crossing, flat(), "s.toml"); }).find("overlaps rod"), std::string::npos);
  // Parallel rods 3 nm apart (radius 1 nm) do not touch.
  Scene parallel;
  parallel.rods = {rod(0.4e-6, 0.5e-6, 0.9e-6, 0.5e-6, 1e-9), rod(0.4e-6, 0.503e-6, 0.9e-6, 0.503e-6, 1e-9)};
  EXPECT_NO_THROW(rest_on(parallel, flat(), "s.toml"));
}

TEST(Scene, BadObjectsAreNamedWithTheirFileIndexAndKey) {
  const SceneArea area = area_of(flat());
  const auto message = [&](Scene s) { return error_of([&] { validate(s, area, "my.toml"); }); };
  Scene s;
  s.spheres = {sphere(1e-6, 1e-6, 25e-9), sphere(1e-6, 1.5e-6, -1e-9)};
  EXPECT_NE(message(s).find("my.toml: sphere 2 of 2: radius"), std::string::npos) << message(s);
  s.spheres[1].radius = NAN;
  EXPECT_NE(message(s).find("radius"), std::string::npos);
  s.spheres[1] = sphere(3e-6, 1e-6, 25e-9);
  EXPECT_NE(message(s).find("sphere 2 of 2: x"), std::string::npos) << message(s);
  s.spheres[1] = sphere(1e-6, -1e-9, 25e-9);
  EXPECT_NE(message(s).find("sphere 2 of 2: y"), std::string::npos) << message(s);
  s.spheres[1] = sphere(1e-6, 1.5e-6, 25e-9, "unobtainium");
  EXPECT_NE(message(s).find("sphere 2 of 2: material"), std::string::npos) << message(s);
  EXPECT_NE(message(s).find("cnt"), std::string::npos) << "the known materials are listed";
  s.spheres.pop_back();
  EXPECT_EQ(message(s), "(nothing thrown)");

  Scene r;
  r.rods = {rod(0.4e-6, 0.5e-6, 2.5e-6, 0.5e-6, 1e-9)};
  EXPECT_NE(message(r).find("rod 1 of 1: x1"), std::string::npos) << message(r);
  r.rods = {rod(0.4e-6, 0.5e-6, 0.4e-6 + 1e-9, 0.5e-6, 1e-9)};
  EXPECT_NE(message(r).find("longer than its diameter"), std::string::npos) << message(r);
  r.rods = {rod(0.4e-6, 0.5e-6, 0.9e-6, 0.5e-6, 0.0)};
  EXPECT_NE(message(r).find("rod 1 of 1: radius"), std::string::npos) << message(r);
}

}  // namespace
}  // namespace telenano::objects
