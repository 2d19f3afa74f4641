// Closed, lit meshes of the glyphs drawn over the scan (the tip's ball and
// cone, the objects' spheres and tubes) and the one way they are drawn:
// lit where visible, then faintly where the surface hides them.
#pragma once

#include <Eigen/Core>

#include "draw_context.hpp"
#include "gl.hpp"

namespace telenano::viewer {

struct GlyphMesh {
  gl::VertexArray vao;
  gl::Buffer vertices;
  GLsizei count = 0;  // vertices, 3 per triangle
};

// Unit sphere (16 stacks x 32 slices), position = normal.
GlyphMesh make_sphere_mesh();
// Unit cone: base disc of radius 1 at z = 0, apex at z = 1, 32 sides.
GlyphMesh make_cone_mesh();
// Unit cylinder: radius 1 around z, from z = 0 to z = 1, open ends, 32 sides.
GlyphMesh make_cylinder_mesh();

// Draws `mesh` with the marker program `lit` (shaders::kMarker), `model`
// mapping its unit shape into G, in `colour` (components in [0, 1]). With
// `xray` the parts the surface hides are drawn again at kHiddenAlpha, so that
// a glyph in a dent or behind a feature stays visible. Leaves the depth test
// as it found it (on, GL_LESS).
void draw_lit(const DrawContext& ctx, GLuint lit, const GlyphMesh& mesh, const Eigen::Matrix4f& model,
              const float* colour, bool xray);

inline constexpr float kHiddenAlpha = 0.4f;  // opacity of the glyphs' hidden parts [-]

}  // namespace telenano::viewer
