// The objects on the substrate: spheres (nanoparticles) and rods (nanotubes,
// nanowires), in the sample frame S [m]. docs/objects.md has the model.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "telenano/core/math.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::objects {

struct Sphere {
  Vec3 centre_S = Vec3::Zero();  // [m]; z once rest_on() has lowered it onto the substrate
  double radius = 0.0;           // [m]
  std::string material;          // a physics::material() name
};

// A straight rod: a cylinder of `radius` around the axis end0_S..end1_S with
// hemispherical caps (a capsule).
struct Rod {
  Vec3 end0_S = Vec3::Zero();  // axis end points [m]; z once rest_on() has lowered them
  Vec3 end1_S = Vec3::Zero();
  double radius = 0.0;   // outer radius [m]
  std::string material;  // a physics::material() name
  // Joined to the rod before it in the scene (its end1 is this one's end0):
  // one elastic chain, as a bent tube is saved (docs/objects.md, "Bending rods").
  bool joined = false;

  // Axis length [m].
  double length() const noexcept { return (end1_S - end0_S).norm(); }
};

enum class ObjectKind : std::uint8_t { kSphere = 0, kRod = 1 };

struct Scene {
  std::vector<Sphere> spheres;
  std::vector<Rod> rods;

  std::size_t size() const noexcept { return spheres.size() + rods.size(); }
  bool empty() const noexcept { return size() == 0; }
};

// Appends a sphere (centre end0_S) or a rod (axis end0_S..end1_S) [m]: how a
// scene is built again from live states, records or messages.
void add_object(Scene& scene, ObjectKind kind, const Vec3& end0_S, const Vec3& end1_S, double radius,
                std::string material, bool joined = false);

// The area objects may lie in, frame S [m]: a scan covers [0, xreal] x [0, yreal].
struct SceneArea {
  double x_min = 0.0, x_max = 0.0;
  double y_min = 0.0, y_max = 0.0;
};
SceneArea area_of(const surface::HeightMap& substrate) noexcept;

// Throws InvalidParameter unless every size is finite and > 0, every
// material is in the physics table, every sphere's centre and every rod's
// ends lie in `area`, and a rod is longer than its diameter. The message
// starts with `where` (the file) and names the object ("sphere 2 of 3") and
// the key ("radius").
void validate(const Scene& scene, const SceneArea& area, std::string_view where);

// Lowers every object onto the substrate (z in metres, as a levelled scan):
// a sphere until it first touches the surface, a rod's ends each as a sphere
// of the rod's radius. Then throws InvalidParameter, named as above, when two
// objects interpenetrate by more than kOverlapTolerance of the smaller radius.
void rest_on(Scene& scene, const surface::HeightMap& substrate, std::string_view where);

// Overlap accepted between resting objects, as a fraction of the smaller
// radius [-]: touching neighbours, as detected in a scan, stay valid.
inline constexpr double kOverlapTolerance = 0.02;
// A joined rod starts within this fraction of its length of the end of the
// rod before it [-] (the files write 17 digits: a saved chain is exact).
inline constexpr double kJoinTolerance = 1e-9;

// The object's name in messages: "sphere 2 of 3" (counted from 1).
std::string object_name(std::string_view kind, std::size_t index, std::size_t count);

}  // namespace telenano::objects
