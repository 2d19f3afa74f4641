// Every program of the viewer compiles and links on the EGL context and has
// the uniforms its drawing pass sets (a uniform the driver dropped as unused
// would be set in vain).
#include "shader_sources.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl_context.hpp"

namespace telenano::viewer {
namespace {

struct Expected {
  const gl::ProgramSource* program;
  std::vector<std::string> uniforms;  // as surface_grid.cpp, full_mesh.cpp, image_quad.cpp, tip_markers.cpp set them
};

TEST(ShaderSources, EveryProgramLinksWithTheUniformsItsPassSets) {
  TELENANO_REQUIRE_GL();
  const std::vector<Expected> all{
      {&shaders::kSurfaceGrid,
       {"u_height", "u_palette", "u_range", "u_first", "u_step", "u_size", "u_lod", "u_half", "u_zscale", "u_mvp",
        "u_eye", "u_light"}},
      {&shaders::kFullMesh, {"u_palette", "u_range", "u_zscale", "u_mvp", "u_eye", "u_light"}},
      {&shaders::kImage, {"u_height", "u_palette", "u_range", "u_half", "u_z", "u_mvp"}},
      {&shaders::kMarker, {"u_model", "u_normal_matrix", "u_mvp", "u_colour", "u_alpha", "u_eye", "u_light"}},
      {&shaders::kDottedLine, {"u_mvp", "u_dash", "u_colour"}},
  };
  for (const Expected& e : all) {
    const std::string name(e.program->name);
    gl::Program p;
    ASSERT_NO_THROW(p = gl::Program(gl::make_program(*e.program))) << name;
    GLint active = 0;
    glGetProgramiv(p.get(), GL_ACTIVE_UNIFORMS, &active);
    EXPECT_EQ(active, static_cast<GLint>(e.uniforms.size())) << name << ": no uniform beyond those set";
    for (const std::string& u : e.uniforms) EXPECT_GE(glGetUniformLocation(p.get(), u.c_str()), 0) << name << ": " << u;
  }
}

}  // namespace
}  // namespace telenano::viewer
