// An RGBA8 image as a mip-mapped GL texture, for ImGui::Image: the figure of
// an experiment shown in the GUI's panel. Needs a current GL context;
// graphics thread, setup-time code.
#pragma once

#include <memory>

#include "telenano/viewer/image.hpp"

namespace telenano::viewer {

class ImageTexture {
 public:
  ImageTexture();
  ~ImageTexture();
  ImageTexture(const ImageTexture&) = delete;
  ImageTexture& operator=(const ImageTexture&) = delete;

  // Replaces the texture with `image` (rows top-first, as ImGui::Image's
  // v = 0 at the top wants them). Throws Error when GL refuses it (larger
  // than GL_MAX_TEXTURE_SIZE).
  void upload(const RgbaImage& image);

  unsigned int id() const noexcept;                // the GL texture name (0 before the first upload)
  int width() const noexcept { return width_; }    // [px]
  int height() const noexcept { return height_; }  // [px]

 private:
  struct Gl;
  std::unique_ptr<Gl> gl_;
  int width_ = 0, height_ = 0;
};

}  // namespace telenano::viewer
