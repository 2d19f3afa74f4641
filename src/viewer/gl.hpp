// The OpenGL 3.3 core API without a loader (GLVND's libOpenGL exports every
// entry point and dispatches to the current context) and small owners of GL
// objects. Private to the viewer: public headers never include GL.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <span>
#include <string_view>
#include <utility>

#include <GL/glcorearb.h>

#include "telenano/viewer/image.hpp"

namespace telenano::viewer::gl {

// Throws Error("OpenGL: <where>: <error name>") when glGetError reports one.
// Setup code only: the call makes the driver finish queued work.
void check(std::string_view where);

// A program's GLSL: each stage as the pieces glShaderSource joins in order
// (the first holds the #version line), so that stages share functions.
struct ProgramSource {
  std::string_view name;  // for the driver's messages: "surface grid"
  std::span<const char* const> vertex;
  std::span<const char* const> fragment;
};

// Compiles and links `source`; throws Error naming the program with the
// driver's log when either stage fails.
GLuint make_program(const ProgramSource& source);

// The bound read framebuffer's pixels in [0, width) x [0, height) as RGBA8,
// rows turned top-first (GL's are bottom-first).
RgbaImage read_rgba(int width, int height);

// One GL object name owned by a C++ object: deleted with the object, moved,
// never copied. Delete is a function taking the name.
template <void (*Delete)(GLuint)>
class Owned {
 public:
  Owned() = default;
  explicit Owned(GLuint id) noexcept : id_(id) {}
  ~Owned() { reset(); }
  Owned(Owned&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  Owned& operator=(Owned&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;

  GLuint get() const noexcept { return id_; }
  void reset() noexcept {
    if (id_ != 0) Delete(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

void delete_buffer(GLuint id);
void delete_vertex_array(GLuint id);
void delete_texture(GLuint id);
void delete_sampler(GLuint id);
void delete_program(GLuint id);
void delete_framebuffer(GLuint id);
void delete_renderbuffer(GLuint id);

using Buffer = Owned<delete_buffer>;
using VertexArray = Owned<delete_vertex_array>;
using Texture = Owned<delete_texture>;
using Sampler = Owned<delete_sampler>;
using Program = Owned<delete_program>;
using Framebuffer = Owned<delete_framebuffer>;
using Renderbuffer = Owned<delete_renderbuffer>;

Buffer make_buffer();
VertexArray make_vertex_array();
Texture make_texture();
Sampler make_sampler();
Framebuffer make_framebuffer();
Renderbuffer make_renderbuffer();

}  // namespace telenano::viewer::gl
