#include "height_texture.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "telenano/core/error.hpp"

namespace telenano::viewer {

void HeightTexture::create(const HeightPyramid& pyramid) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  const int side = std::max(pyramid.width(0), pyramid.height(0));
  if (side > max_size)
    throw InvalidParameter("surface.xres", side,
                           fmt::format("this OpenGL driver takes textures of at most {} px a side", max_size));
  texture_ = gl::make_texture();
  glBindTexture(GL_TEXTURE_2D, texture_.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (int k = 0; k < pyramid.levels(); ++k)
    glTexImage2D(GL_TEXTURE_2D, k, GL_R32F, pyramid.width(k), pyramid.height(k), 0, GL_RED, GL_FLOAT, pyramid.data(k));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, pyramid.levels() - 1);
  // Outside the scan the surface continues flat (docs/notation.md, sampling).
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl::check(
      fmt::format("height texture {} x {} (R32F, {} levels)", pyramid.width(0), pyramid.height(0), pyramid.levels()));
}

void HeightTexture::upload(const HeightPyramid& pyramid, const LevelRects& dirty) noexcept {
  glBindTexture(GL_TEXTURE_2D, texture_.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (int k = 0; k < pyramid.levels(); ++k) {
    const TexelRect& r = dirty[static_cast<std::size_t>(k)];
    if (r.empty()) continue;
    // Read the rectangle straight out of the level's rows: no staging copy.
    glPixelStorei(GL_UNPACK_ROW_LENGTH, pyramid.width(k));
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, r.x);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, r.y);
    glTexSubImage2D(GL_TEXTURE_2D, k, r.x, r.y, r.w, r.h, GL_RED, GL_FLOAT, pyramid.data(k));
  }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
}

std::vector<float> HeightTexture::download(int level, int width, int height) const {
  std::vector<float> out(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  glBindTexture(GL_TEXTURE_2D, texture_.get());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_2D, level, GL_RED, GL_FLOAT, out.data());
  gl::check("glGetTexImage (height texture)");
  return out;
}

}  // namespace telenano::viewer
