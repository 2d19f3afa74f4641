#include "full_mesh.hpp"

#include <algorithm>
#include <cstdint>

#include "shader_sources.hpp"
#include "surface_grid.hpp"

namespace telenano::viewer {

MeshLayout mesh_layout(const HeightPyramid& pyramid, const DisplayFrame& frame) noexcept {
  MeshLayout l;
  l.w = pyramid.width(0);
  l.h = pyramid.height(0);
  l.half_x = frame.half_x();
  l.half_y = frame.half_y();
  l.dx_G = 2.0 * l.half_x / l.w;
  l.dy_G = 2.0 * l.half_y / l.h;
  return l;
}

void fill_mesh_row(const HeightPyramid& pyramid, const MeshLayout& l, int j, int i0, int i1, float* out) noexcept {
  const float* h = pyramid.data(0);
  const auto at = [&](int i, int jj) {
    return h[static_cast<std::size_t>(std::clamp(jj, 0, l.h - 1)) * static_cast<std::size_t>(l.w) +
             static_cast<std::size_t>(std::clamp(i, 0, l.w - 1))];
  };
  const int jm = std::max(j - 1, 0), jp = std::min(j + 1, l.h - 1);
  for (int i = i0; i < i1; ++i) {
    const int im = std::max(i - 1, 0), ip = std::min(i + 1, l.w - 1);
    float* v = out + static_cast<std::size_t>(i - i0) * kFloatsPerVertex;
    v[0] = static_cast<float>((i + 0.5) * l.dx_G - l.half_x);
    v[1] = static_cast<float>((j + 0.5) * l.dy_G - l.half_y);
    v[2] = at(i, j);
    v[3] = ip > im ? static_cast<float>((at(ip, j) - at(im, j)) / ((ip - im) * l.dx_G)) : 0.0f;
    v[4] = jp > jm ? static_cast<float>((at(i, jp) - at(i, jm)) / ((jp - jm) * l.dy_G)) : 0.0f;
  }
}

FullMesh::FullMesh()
    : program_(gl::make_program(shaders::kFullMesh)),
      vao_(gl::make_vertex_array()),
      vertices_(gl::make_buffer()),
      indices_(gl::make_buffer()) {}

void FullMesh::create(const HeightPyramid& pyramid, const DisplayFrame& frame) {
  layout_ = mesh_layout(pyramid, frame);
  const int w = layout_.w, h = layout_.h;
  const std::size_t stride = static_cast<std::size_t>(w) * kFloatsPerVertex;
  std::vector<float> v(stride * static_cast<std::size_t>(h));
  for (int j = 0; j < h; ++j) fill_mesh_row(pyramid, layout_, j, 0, w, v.data() + static_cast<std::size_t>(j) * stride);
  const std::vector<std::uint32_t> idx = cell_triangles(w - 1, h - 1);
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kFloatsPerVertex * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, kFloatsPerVertex * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  upload_indices(indices_.get(), idx);
  glBindVertexArray(0);
  index_count_ = static_cast<GLsizei>(idx.size());
  row_.assign(stride, 0.0f);
  gl::check("full mesh buffers");
}

void FullMesh::update(const HeightPyramid& pyramid, const TexelRect& dirty) noexcept {
  const int w = layout_.w, h = layout_.h;
  if (dirty.empty() || w == 0) return;
  const int i0 = std::max(dirty.x - 1, 0), i1 = std::min(dirty.x + dirty.w + 1, w);
  const int j0 = std::max(dirty.y - 1, 0), j1 = std::min(dirty.y + dirty.h + 1, h);
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  for (int j = j0; j < j1; ++j) {
    fill_mesh_row(pyramid, layout_, j, i0, i1, row_.data());
    const std::size_t first =
        (static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i0)) * kFloatsPerVertex *
        sizeof(float);
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first),
                    static_cast<GLsizeiptr>(static_cast<std::size_t>(i1 - i0) * kFloatsPerVertex * sizeof(float)),
                    row_.data());
  }
}

std::size_t FullMesh::draw(const DrawContext& ctx) {
  const GLuint p = program_.get();
  glUseProgram(p);
  bind_palette(p, ctx);
  set_lit_surface(p, ctx);
  glBindVertexArray(vao_.get());
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  return static_cast<std::size_t>(index_count_) / 3;
}

}  // namespace telenano::viewer
