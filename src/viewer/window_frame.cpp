#include "telenano/viewer/window_frame.hpp"

#include "gl.hpp"

namespace telenano::viewer {

void clear_window(int fb_width, int fb_height, const std::array<float, 3>& background) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb_width, fb_height);
  glClearColor(background[0], background[1], background[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void window_viewport(int fb_width, int fb_height) { glViewport(0, 0, fb_width, fb_height); }

RgbaImage read_window(int fb_width, int fb_height) {
  glReadBuffer(GL_BACK);
  return gl::read_rgba(fb_width, fb_height);
}

}  // namespace telenano::viewer
