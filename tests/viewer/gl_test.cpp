// The GL helpers: programs from pieces and their errors, owned names, the
// error check and the pixel read.
#include "gl.hpp"

#include <string>

#include <gtest/gtest.h>

#include "gl_context.hpp"
#include "telenano/core/error.hpp"
#include "telenano/viewer/offscreen_target.hpp"

namespace telenano::viewer {
namespace {

constexpr const char* kVersion = "#version 330 core\n";
constexpr const char* kVertex = "layout(location = 0) in vec2 a_p;\nvoid main() { gl_Position = vec4(a_p, 0.0, 1.0); }\n";
constexpr const char* kShared = "uniform vec3 u_colour;\nvec4 colour() { return vec4(u_colour, 1.0); }\n";
constexpr const char* kFragment = "out vec4 o_colour;\nvoid main() { o_colour = colour(); }\n";

std::string message_of(const gl::ProgramSource& s) {
  try {
    gl::Program p(gl::make_program(s));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Gl, AProgramIsItsPiecesJoinedInOrder) {
  TELENANO_REQUIRE_GL();
  const char* vertex[] = {kVersion, kVertex};
  const char* fragment[] = {kVersion, kShared, kFragment};
  gl::Program p(gl::make_program({"pieces", vertex, fragment}));
  EXPECT_NE(p.get(), 0u);
  EXPECT_GE(glGetUniformLocation(p.get(), "u_colour"), 0) << "the shared piece's uniform";
  // Without the shared piece the fragment stage does not compile, and says which program and stage.
  const char* alone[] = {kVersion, kFragment};
  const std::string m = message_of({"pieces", vertex, alone});
  EXPECT_NE(m.find("shader 'pieces' (fragment) does not compile"), std::string::npos) << m;
  const char* no_version[] = {kVertex};
  EXPECT_NE(message_of({"unversioned", no_version, fragment}).find("'unversioned' (vertex)"), std::string::npos);
}

TEST(Gl, ALinkErrorNamesTheProgram) {
  TELENANO_REQUIRE_GL();
  const char* vertex[] = {kVersion, kVertex};
  // A function declared, used and defined nowhere: each stage compiles, the program does not link.
  const char* fragment[] = {kVersion, "vec4 colour();\nout vec4 o;\nvoid main() { o = colour(); }\n"};
  const std::string m = message_of({"unlinked", vertex, fragment});
  EXPECT_NE(m.find("program 'unlinked' does not link"), std::string::npos) << m;
}

TEST(Gl, AnOwnedNameIsDeletedWithItsOwnerAndMoved) {
  TELENANO_REQUIRE_GL();
  gl::Texture t = gl::make_texture();
  const GLuint id = t.get();
  ASSERT_NE(id, 0u);
  glBindTexture(GL_TEXTURE_2D, id);  // a name becomes a texture once bound
  glBindTexture(GL_TEXTURE_2D, 0);
  EXPECT_EQ(glIsTexture(id), GL_TRUE);
  gl::Texture moved = std::move(t);
  EXPECT_EQ(t.get(), 0u);  // the owner moved from holds no name
  EXPECT_EQ(moved.get(), id);
  moved.reset();
  EXPECT_EQ(glIsTexture(id), GL_FALSE);
  for (GLuint n : {gl::make_buffer().get(), gl::make_vertex_array().get(), gl::make_sampler().get(),
                   gl::make_framebuffer().get(), gl::make_renderbuffer().get()})
    EXPECT_NE(n, 0u);
}

TEST(Gl, CheckNamesWhereTheErrorArose) {
  TELENANO_REQUIRE_GL();
  EXPECT_NO_THROW(gl::check("nothing wrong"));
  glEnable(0xffff);  // not a capability
  try {
    gl::check("enabling nonsense");
    FAIL() << "no error reported";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "OpenGL: enabling nonsense: GL_INVALID_ENUM");
  }
  EXPECT_NO_THROW(gl::check("after the error was read"));
}

TEST(Gl, ReadRgbaTurnsTheRowsTopFirst) {
  TELENANO_REQUIRE_GL();
  OffscreenTarget t(8, 6, 0);
  t.bind();
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 5, 8, 1);  // GL's top row
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const RgbaImage img = gl::read_rgba(8, 6);
  ASSERT_EQ(img.pixels.size(), 8u * 6 * 4);
  EXPECT_EQ(img.at(3, 0), (Rgb8{255, 0, 0}));
  EXPECT_EQ(img.at(3, 1), (Rgb8{0, 255, 0}));
  EXPECT_EQ(img.at(7, 5), (Rgb8{0, 255, 0}));
}

}  // namespace
}  // namespace telenano::viewer
