#include "surface_grid.hpp"

#include "shader_sources.hpp"

namespace telenano::viewer {

std::vector<std::uint32_t> cell_triangles(int cols, int rows) {
  std::vector<std::uint32_t> idx;
  if (cols < 1 || rows < 1) return idx;
  idx.reserve(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows) * 6);
  const auto at = [cols](int i, int j) { return static_cast<std::uint32_t>(j * (cols + 1) + i); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
      idx.insert(idx.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  return idx;
}

void upload_indices(GLuint buffer, const std::vector<std::uint32_t>& indices) {
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
}

SurfaceGrid::SurfaceGrid()
    : program_(gl::make_program(shaders::kSurfaceGrid)),
      vao_(gl::make_vertex_array()),
      vertices_(gl::make_buffer()),
      indices_(gl::make_buffer()) {}

void SurfaceGrid::build(int cols, int rows) {
  std::vector<float> v;
  v.reserve(static_cast<std::size_t>(cols + 1) * static_cast<std::size_t>(rows + 1) * 2);
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i <= cols; ++i) {
      v.push_back(static_cast<float>(i));
      v.push_back(static_cast<float>(j));
    }
  }
  const std::vector<std::uint32_t> idx = cell_triangles(cols, rows);
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  upload_indices(indices_.get(), idx);
  glBindVertexArray(0);
  cols_ = cols;
  rows_ = rows;
  index_count_ = static_cast<GLsizei>(idx.size());
}

std::size_t SurfaceGrid::draw(const DrawContext& ctx, const GridChoice& grid) {
  if (grid.cols != cols_ || grid.rows != rows_) build(grid.cols, grid.rows);
  const GLuint p = program_.get();
  glUseProgram(p);
  bind_heights(p, ctx, ctx.sampler_smooth);
  bind_palette(p, ctx);
  set_lit_surface(p, ctx);
  glUniform2f(uniform(p, "u_first"), static_cast<float>(grid.x0), static_cast<float>(grid.y0));
  glUniform1f(uniform(p, "u_step"), static_cast<float>(grid.step));
  glUniform2f(uniform(p, "u_size"), static_cast<float>(ctx.xres), static_cast<float>(ctx.yres));
  glUniform1f(uniform(p, "u_lod"), static_cast<float>(grid.lod));
  glUniform2f(uniform(p, "u_half"), static_cast<float>(ctx.frame.half_x()), static_cast<float>(ctx.frame.half_y()));
  glBindVertexArray(vao_.get());
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glBindSampler(0, 0);
  return static_cast<std::size_t>(index_count_) / 3;
}

}  // namespace telenano::viewer
