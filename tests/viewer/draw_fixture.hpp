// A drawing pass's inputs for the tests of the viewer's private GL classes:
// an offscreen target cleared to a background nothing else has, a scan's
// height texture and the gray palette, and a DrawContext that looks straight
// down on frame G with G's x and y spread over the target.
#pragma once

#include <cmath>
#include <utility>

#include "draw_context.hpp"
#include "gl.hpp"
#include "height_texture.hpp"
#include "telenano/viewer/height_pyramid.hpp"
#include "telenano/viewer/offscreen_target.hpp"
#include "telenano/viewer/palette.hpp"

namespace telenano::viewer::test {

inline constexpr Rgb8 kBackground{0, 0, 255};  // blue: no pass draws it

// xres x yres over 1 um x (yres/xres) um, heights a plane rising along x
// (0 .. 2 nm) with a little of y: every pixel differs from its neighbours.
inline surface::HeightMap plane_map(std::size_t xres, std::size_t yres) {
  surface::HeightMap m = surface::make_height_map(xres, yres, 1e-6, 1e-6 * static_cast<double>(yres) / static_cast<double>(xres));
  for (std::size_t r = 0; r < yres; ++r)
    for (std::size_t c = 0; c < xres; ++c)
      m.set(r, c, 2e-9 * static_cast<double>(c) / static_cast<double>(xres - 1) + 0.02e-9 * static_cast<double>(r));
  return m;
}

struct DrawFixture {
  OffscreenTarget target;
  HeightPyramid pyramid;
  DisplayFrame frame;
  HeightTexture heights;
  gl::Texture palette = gl::make_texture();
  gl::Sampler smooth = gl::make_sampler();
  gl::Sampler pixels = gl::make_sampler();
  DrawContext ctx;

  // `zoom` widens G's x and y on screen: 1 puts G's [-0.5, 0.5] across the target.
  DrawFixture(const surface::HeightMap& map, int size, double zoom = 1.0) : target(size, size, 0) {
    frame = make_display_frame(map);
    const auto [lo, hi] = map.z_range();
    pyramid.build(map, frame.z_ref);
    heights.create(pyramid);
    const PaletteTable& table = palette_table(Palette::kGray);
    glBindTexture(GL_TEXTURE_1D, palette.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB8, static_cast<GLsizei>(kPaletteSize), 0, GL_RGB, GL_UNSIGNED_BYTE,
                 table.data());
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAX_LEVEL, 0);
    // As the renderer's: trilinear, linear (3-D) or nearest (2-D) magnification.
    for (auto [s, mag] : {std::pair{smooth.get(), GL_LINEAR}, std::pair{pixels.get(), GL_NEAREST}}) {
      glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, mag);
      glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    // Seen from +z: x right, y up; heights (z_G of order 0.25) squeezed into the depth range, nearer is higher.
    ctx.mvp = Eigen::Matrix4f::Identity();
    ctx.mvp(0, 0) = ctx.mvp(1, 1) = static_cast<float>(2.0 * zoom);
    ctx.mvp(2, 2) = -0.1f;
    ctx.eye_G = {0.0f, 0.0f, 10.0f};
    ctx.light_G = {0.0f, 0.0f, 1.0f};
    ctx.frame = frame;
    ctx.range_lo = static_cast<float>(lo - frame.z_ref);
    ctx.range_hi = static_cast<float>(hi - frame.z_ref);
    ctx.xres = pyramid.width(0);
    ctx.yres = pyramid.height(0);
    ctx.height_texture = heights.id();
    ctx.palette_texture = palette.get();
    ctx.sampler_smooth = smooth.get();
    ctx.sampler_pixels = pixels.get();
  }

  // The passes leave their program in use: let it go before it is deleted,
  // so that no later test restores a deleted program (ImGui's backend does).
  ~DrawFixture() {
    glUseProgram(0);
    glActiveTexture(GL_TEXTURE0);
  }

  // Binds the target and clears it to kBackground, depth to 1, depth test on.
  void clear() {
    target.bind();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(kBackground.r / 255.0f, kBackground.g / 255.0f, kBackground.b / 255.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
  }

  // The target's column of G's x, row of G's y (top row 0) [px].
  int column(double x_G, double zoom = 1.0) const {
    return static_cast<int>(std::floor((zoom * 2.0 * x_G + 1.0) * 0.5 * target.width()));
  }
  int row(double y_G, double zoom = 1.0) const {
    return target.height() - 1 - static_cast<int>(std::floor((zoom * 2.0 * y_G + 1.0) * 0.5 * target.height()));
  }
};

}  // namespace telenano::viewer::test
