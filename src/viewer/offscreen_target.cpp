#include "telenano/viewer/offscreen_target.hpp"

#include <algorithm>
#include <memory>

#include <fmt/format.h>

#include "gl.hpp"
#include "telenano/core/error.hpp"

namespace telenano::viewer {

struct OffscreenTarget::Gl {
  gl::Framebuffer draw;  // what the renderer draws into (multisampled when samples > 0)
  gl::Renderbuffer colour;
  gl::Renderbuffer depth;
  gl::Framebuffer resolve;  // single-sampled copy to read from (samples > 0 only)
  gl::Renderbuffer resolved;
};

namespace {

void attach(GLuint fb, GLuint colour, GLuint depth, int w, int h, int samples) {
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  if (depth != 0) {
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  }
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error(fmt::format("OpenGL: offscreen framebuffer {}x{} ({} samples) incomplete (status 0x{:04x})", w, h,
                            samples, static_cast<unsigned>(status)));
}

}  // namespace

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width < 1 || width > max_size)
    throw InvalidParameter("width", width, fmt::format("must be in [1, {}] px", max_size));
  if (height < 1 || height > max_size)
    throw InvalidParameter("height", height, fmt::format("must be in [1, {}] px", max_size));
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (samples < 0 || samples == 1 || samples > 8) throw InvalidParameter("samples", samples, "must be 0 or in [2, 8]");
  samples_ = std::min(samples, static_cast<int>(max_samples));
  auto g = std::make_unique<Gl>();
  g->draw = gl::make_framebuffer();
  g->colour = gl::make_renderbuffer();
  g->depth = gl::make_renderbuffer();
  attach(g->draw.get(), g->colour.get(), g->depth.get(), width, height, samples_);
  if (samples_ > 0) {
    g->resolve = gl::make_framebuffer();
    g->resolved = gl::make_renderbuffer();
    attach(g->resolve.get(), g->resolved.get(), 0, width, height, 0);
  }
  gl::check("offscreen framebuffer");
  gl_ = g.release();
  bind();
}

OffscreenTarget::~OffscreenTarget() { delete gl_; }

void OffscreenTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->draw.get());
  glViewport(0, 0, width_, height_);
}

void OffscreenTarget::finish() { glFinish(); }

RgbaImage OffscreenTarget::read() {
  GLuint source = gl_->draw.get();
  if (samples_ > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->draw.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_->resolve.get());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    source = gl_->resolve.get();
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  RgbaImage img = gl::read_rgba(width_, height_);
  gl::check("glReadPixels");
  bind();
  return img;
}

}  // namespace telenano::viewer
