#include "telenano/viewer/image_texture.hpp"

#include "gl.hpp"

namespace telenano::viewer {

struct ImageTexture::Gl {
  gl::Texture texture;
};

ImageTexture::ImageTexture() : gl_(std::make_unique<Gl>()) {}
ImageTexture::~ImageTexture() = default;

unsigned int ImageTexture::id() const noexcept { return gl_->texture.get(); }

void ImageTexture::upload(const RgbaImage& image) {
  gl::Texture t = gl::make_texture();
  glBindTexture(GL_TEXTURE_2D, t.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               image.pixels.data());
  // A 1000 px figure is shown about 360 px wide: mip levels keep its lines
  // and text from aliasing when shrunk.
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  gl::check("figure texture upload");
  gl_->texture = std::move(t);
  width_ = image.width;
  height_ = image.height;
}

}  // namespace telenano::viewer
