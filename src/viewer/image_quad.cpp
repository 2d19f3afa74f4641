#include "image_quad.hpp"

#include "shader_sources.hpp"

namespace telenano::viewer {

ImageQuad::ImageQuad()
    : program_(gl::make_program(shaders::kImage)), vao_(gl::make_vertex_array()), vertices_(gl::make_buffer()) {
  const float corners[] = {0.0f, 0.0f, 1.0f, 0.0f, 1.0f, 1.0f, 0.0f, 0.0f, 1.0f, 1.0f, 0.0f, 1.0f};
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
}

void ImageQuad::draw(const DrawContext& ctx, float z_G) {
  const GLuint p = program_.get();
  glUseProgram(p);
  bind_heights(p, ctx, ctx.sampler_pixels);
  bind_palette(p, ctx);
  glUniform2f(uniform(p, "u_half"), static_cast<float>(ctx.frame.half_x()), static_cast<float>(ctx.frame.half_y()));
  glUniform1f(uniform(p, "u_z"), z_G);
  glUniformMatrix4fv(uniform(p, "u_mvp"), 1, GL_FALSE, ctx.mvp.data());
  glBindVertexArray(vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glBindVertexArray(0);
  glBindSampler(0, 0);
}

}  // namespace telenano::viewer
