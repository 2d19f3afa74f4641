// The baseline surface: one vertex per scan pixel and one triangle pair per
// cell between pixel centres, positions and slopes in a vertex buffer (what
// a naive height-field viewer draws). `telenano bench render` measures it
// beside the LOD grid; a patch update rewrites only the vertices it touches.
#pragma once

#include <cstddef>
#include <vector>

#include "draw_context.hpp"
#include "telenano/viewer/height_pyramid.hpp"

namespace telenano::viewer {

// x_G, y_G, h = z - z_ref [m], dh/dx_G, dh/dy_G [m per G]: one vertex.
inline constexpr int kFloatsPerVertex = 5;

// Where the vertices of a pyramid's level 0 sit in G: one per pixel centre.
struct MeshLayout {
  int w = 0, h = 0;                   // vertices along x and y [px]
  double dx_G = 1.0, dy_G = 1.0;      // pixel pitch [G]
  double half_x = 0.5, half_y = 0.5;  // half extents of the scan [G]
};
MeshLayout mesh_layout(const HeightPyramid& pyramid, const DisplayFrame& frame) noexcept;

// Vertices i0 .. i1 - 1 of row j (bottom row 0) into `out`, kFloatsPerVertex
// floats each; the slopes are central differences, one-sided at the edges.
void fill_mesh_row(const HeightPyramid& pyramid, const MeshLayout& layout, int j, int i0, int i1, float* out) noexcept;

class FullMesh {
 public:
  FullMesh();  // compiles the program; throws Error
  // Builds the buffers for the pyramid's level 0 (allocates).
  void create(const HeightPyramid& pyramid, const DisplayFrame& frame);
  // Rewrites the vertices of `dirty` (level-0 texels) and their neighbours,
  // whose slopes depend on them.
  void update(const HeightPyramid& pyramid, const TexelRect& dirty) noexcept;
  // Draws the mesh; returns the number of triangles.
  std::size_t draw(const DrawContext& ctx);

 private:
  gl::Program program_;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  MeshLayout layout_;
  GLsizei index_count_ = 0;
  std::vector<float> row_;  // one row of vertices, reused by update()
};

}  // namespace telenano::viewer
