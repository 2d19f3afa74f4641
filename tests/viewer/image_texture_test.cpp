// An image in a mip-mapped texture: its size, its pixels, its replacement.
#include "telenano/viewer/image_texture.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "gl.hpp"
#include "gl_context.hpp"
#include "telenano/core/error.hpp"

namespace telenano::viewer {
namespace {

RgbaImage test_image(int w, int h) {
  RgbaImage img;
  img.width = w;
  img.height = h;
  img.pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<std::uint8_t>(i * 7 % 256);
  return img;
}

TEST(ImageTexture, HoldsTheImageWithItsMipLevels) {
  TELENANO_REQUIRE_GL();
  ImageTexture t;
  EXPECT_EQ(t.id(), 0u);
  const RgbaImage img = test_image(5, 3);
  t.upload(img);
  EXPECT_NE(t.id(), 0u);
  EXPECT_EQ(t.width(), 5);
  EXPECT_EQ(t.height(), 3);
  glBindTexture(GL_TEXTURE_2D, t.id());
  std::vector<std::uint8_t> back(img.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, img.pixels) << "rows as given: top first";
  GLint w1 = 0, h1 = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w1);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_HEIGHT, &h1);
  EXPECT_EQ(w1, 2);
  EXPECT_EQ(h1, 1);
  glBindTexture(GL_TEXTURE_2D, 0);
}

TEST(ImageTexture, ANewImageReplacesTheOldTexture) {
  TELENANO_REQUIRE_GL();
  ImageTexture t;
  t.upload(test_image(4, 4));
  const unsigned int first = t.id();
  t.upload(test_image(16, 8));
  EXPECT_EQ(t.width(), 16);
  EXPECT_EQ(t.height(), 8);
  EXPECT_NE(t.id(), 0u);
  EXPECT_NE(t.id(), first);
  EXPECT_EQ(glIsTexture(first), GL_FALSE) << "the old texture is deleted";
}

TEST(ImageTexture, ATextureLargerThanGlTakesIsAnError) {
  TELENANO_REQUIRE_GL();
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  RgbaImage img;
  img.width = max_size + 1;
  img.height = 1;
  img.pixels.resize(static_cast<std::size_t>(img.width) * 4);
  ImageTexture t;
  EXPECT_THROW(t.upload(img), Error);
  EXPECT_EQ(t.width(), 0) << "nothing replaced";
}

}  // namespace
}  // namespace telenano::viewer
