// The 3-D surface on the level-of-detail grid (lod.hpp): a grid of
// cols x rows cells whose vertices read their heights from the texture in the
// vertex shader. The grid's buffers depend only on (cols, rows) and are
// rebuilt when the zoom changes them, never when the data changes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "draw_context.hpp"
#include "telenano/viewer/lod.hpp"

namespace telenano::viewer {

// Two counter-clockwise triangles per cell of a cols x rows grid whose
// (cols + 1) x (rows + 1) vertices are numbered row by row: the indices of
// the LOD grid and of the full mesh (allocates).
std::vector<std::uint32_t> cell_triangles(int cols, int rows);

// Uploads `indices` into `buffer` as the bound vertex array's element buffer.
void upload_indices(GLuint buffer, const std::vector<std::uint32_t>& indices);

class SurfaceGrid {
 public:
  SurfaceGrid();  // compiles the program; throws Error
  // Draws `grid` (depth test on). Returns the number of triangles.
  std::size_t draw(const DrawContext& ctx, const GridChoice& grid);

 private:
  void build(int cols, int rows);

  gl::Program program_;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  int cols_ = 0, rows_ = 0;
  GLsizei index_count_ = 0;
};

}  // namespace telenano::viewer
