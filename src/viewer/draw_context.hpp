// What every drawing pass of one frame shares: the matrices and light in
// frame G, the scan's frame and colour range, and the textures to read.
#pragma once

#include <Eigen/Core>

#include "gl.hpp"
#include "telenano/viewer/display_frame.hpp"

namespace telenano::viewer {

struct DrawContext {
  Eigen::Matrix4f mvp;      // G -> clip
  Eigen::Vector3f eye_G;    // [G]
  Eigen::Vector3f light_G;  // unit vector toward the light [-]
  DisplayFrame frame;
  float range_lo = 0.0f;       // height at the palette's first entry, z - z_ref [m]
  float range_hi = 1.0f;       // height at its last entry [m]
  int xres = 1, yres = 1;      // level-0 texels
  GLuint height_texture = 0;   // R32F mip pyramid
  GLuint palette_texture = 0;  // 1-D RGB8, 256 entries
  GLuint sampler_smooth = 0;   // trilinear, linear magnification (3-D)
  GLuint sampler_pixels = 0;   // trilinear, nearest magnification (2-D: crisp pixels)
};

// Sets a uniform by name on the bound program (silently absent names are
// skipped, as GL does for location -1).
inline GLint uniform(GLuint program, const char* name) { return glGetUniformLocation(program, name); }

// The scan's heights on texture unit 0 through `sampler`, for the bound program's u_height.
inline void bind_heights(GLuint program, const DrawContext& ctx, GLuint sampler) {
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, ctx.height_texture);
  glBindSampler(0, sampler);
  glUniform1i(uniform(program, "u_height"), 0);
}

// The palette on texture unit 1 (its own filtering), for u_palette, and the
// heights at its ends, u_range.
inline void bind_palette(GLuint program, const DrawContext& ctx) {
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_1D, ctx.palette_texture);
  glBindSampler(1, 0);
  glUniform1i(uniform(program, "u_palette"), 1);
  glUniform2f(uniform(program, "u_range"), ctx.range_lo, ctx.range_hi);
}

// What the lit surfaces' programs (grid, full mesh) share: the vertical
// scale, the matrix, the eye and the light.
inline void set_lit_surface(GLuint program, const DrawContext& ctx) {
  glUniform1f(uniform(program, "u_zscale"), static_cast<float>(ctx.frame.z_scale()));
  glUniformMatrix4fv(uniform(program, "u_mvp"), 1, GL_FALSE, ctx.mvp.data());
  glUniform3fv(uniform(program, "u_eye"), 1, ctx.eye_G.data());
  glUniform3fv(uniform(program, "u_light"), 1, ctx.light_G.data());
}

}  // namespace telenano::viewer
