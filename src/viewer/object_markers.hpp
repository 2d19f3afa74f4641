// The objects on the scan (scene.hpp's ObjectGlyph): spheres and tubes in
// the display frame G, with its vertical exaggeration, so that an object
// sits on the drawn surface where it rests on the sample.
#pragma once

#include <vector>

#include "draw_context.hpp"
#include "glyph_mesh.hpp"
#include "telenano/viewer/scene.hpp"

namespace telenano::viewer {

inline constexpr float kObjectColour[3] = {0.30f, 0.85f, 0.75f};     // teal: apart from the palettes
inline constexpr float kHighlightColour[3] = {1.00f, 0.45f, 0.10f};  // orange: the pushed object

// model for a unit sphere (centre 0, radius 1) -> G: a sphere of `radius`
// [m] at c_S, scaled as the frame scales S.
Eigen::Matrix4f sphere_model(const DisplayFrame& frame, const Vec3& c_S, double radius) noexcept;
// model for a unit cylinder (radius 1 around z, z in [0, 1]) -> G: a tube of
// `radius` [m] from a_S to b_S; a zero matrix (nothing to draw) for a_S == b_S.
Eigen::Matrix4f tube_model(const DisplayFrame& frame, const Vec3& a_S, const Vec3& b_S, double radius) noexcept;

class ObjectMarkers {
 public:
  ObjectMarkers();  // compiles the program, builds the meshes; throws Error
  // Draws every glyph; in the 2-D view over the image (no depth test), in
  // 3-D with the parts the surface hides drawn faintly.
  void draw(const DrawContext& ctx, const std::vector<ObjectGlyph>& objects, bool view_2d);

 private:
  gl::Program lit_;
  GlyphMesh sphere_;
  GlyphMesh tube_;
};

}  // namespace telenano::viewer
