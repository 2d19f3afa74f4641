// The tip's glyphs on screen: the ball (a UV sphere), the force cone and the
// dotted lines, drawn from the geometry of tip_glyphs.hpp with the depth test
// on, so the surface hides what lies behind it.
#pragma once

#include "draw_context.hpp"
#include "glyph_mesh.hpp"
#include "telenano/viewer/palette.hpp"
#include "telenano/viewer/tip_glyphs.hpp"

namespace telenano::viewer {

// Colours of the glyphs (components in [0, 1]).
inline constexpr float kBallContact[3] = {0.92f, 0.08f, 0.06f};  // red: in contact (paper Sec. 4.2)
inline constexpr float kBallFree[3] = {0.20f, 0.55f, 1.00f};     // blue: not touching
inline constexpr float kConeColour[3] = {1.00f, 0.82f, 0.10f};   // yellow: the force
inline constexpr float kSurfaceLine[3] = {1.00f, 1.00f, 1.00f};  // ball to surface
inline constexpr float kAxisLine[3] = {0.70f, 0.85f, 1.00f};     // ball to the axes

class TipMarkers {
 public:
  TipMarkers();  // compiles the programs and builds the sphere and cone meshes; throws Error
  void draw_ball(const DrawContext& ctx, const Vec3& centre_G, double radius, bool in_contact);
  void draw_cone(const DrawContext& ctx, const Cone& cone);
  void draw_lines(const DrawContext& ctx, const TipLines& lines);

 private:
  gl::Program lit_;
  gl::Program dotted_;
  GlyphMesh sphere_;
  GlyphMesh cone_;
  gl::VertexArray line_vao_;
  gl::Buffer line_vertices_;
};

}  // namespace telenano::viewer
