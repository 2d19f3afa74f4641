#include "gl.hpp"

#include <algorithm>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "telenano/core/error.hpp"

namespace telenano::viewer::gl {
namespace {

const char* error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

// Empty when a shader compiled or a program linked (status: GL_COMPILE_STATUS
// or GL_LINK_STATUS); otherwise its info log, and the object is deleted.
template <class GetIv, class GetLog, class Delete>
std::optional<std::string> failure_log(GLuint object, GLenum status, GetIv get_iv, GetLog get_log, Delete remove) {
  GLint ok = 0;
  get_iv(object, status, &ok);
  if (ok != GL_FALSE) return std::nullopt;
  char log[2048] = {};
  get_log(object, sizeof log, nullptr, log);
  remove(object);
  return std::string(log);
}

GLuint compile(std::string_view name, GLenum stage, std::span<const char* const> pieces) {
  const GLuint s = glCreateShader(stage);
  glShaderSource(s, static_cast<GLsizei>(pieces.size()), pieces.data(), nullptr);
  glCompileShader(s);
  if (const auto log = failure_log(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, glDeleteShader)) {
    throw Error(fmt::format("OpenGL: shader '{}' ({}) does not compile: {}", name,
                            stage == GL_VERTEX_SHADER ? "vertex" : "fragment", *log));
  }
  return s;
}

// A new object name from glGen*(1, ...), owned.
template <class Owner, void (*Generate)(GLsizei, GLuint*)>
Owner generate() {
  GLuint id = 0;
  Generate(1, &id);
  return Owner(id);
}

}  // namespace

void check(std::string_view where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw Error(fmt::format("OpenGL: {}: {}", where, error_name(e)));
}

GLuint make_program(const ProgramSource& source) {
  const GLuint vs = compile(source.name, GL_VERTEX_SHADER, source.vertex);
  GLuint fs = 0;
  try {
    fs = compile(source.name, GL_FRAGMENT_SHADER, source.fragment);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  if (const auto log = failure_log(p, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, glDeleteProgram)) {
    throw Error(fmt::format("OpenGL: program '{}' does not link: {}", source.name, *log));
  }
  return p;
}

RgbaImage read_rgba(int width, int height) {
  RgbaImage img;
  img.width = width;
  img.height = height;
  img.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(
        img.pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * stride),
        img.pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y + 1) * stride),
        img.pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(height - 1 - y) * stride));
  return img;
}

void delete_buffer(GLuint id) { glDeleteBuffers(1, &id); }
void delete_vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
void delete_texture(GLuint id) { glDeleteTextures(1, &id); }
void delete_sampler(GLuint id) { glDeleteSamplers(1, &id); }
void delete_program(GLuint id) { glDeleteProgram(id); }
void delete_framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
void delete_renderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }

Buffer make_buffer() { return generate<Buffer, glGenBuffers>(); }
VertexArray make_vertex_array() { return generate<VertexArray, glGenVertexArrays>(); }
Texture make_texture() { return generate<Texture, glGenTextures>(); }
Sampler make_sampler() { return generate<Sampler, glGenSamplers>(); }
Framebuffer make_framebuffer() { return generate<Framebuffer, glGenFramebuffers>(); }
Renderbuffer make_renderbuffer() { return generate<Renderbuffer, glGenRenderbuffers>(); }

}  // namespace telenano::viewer::gl
