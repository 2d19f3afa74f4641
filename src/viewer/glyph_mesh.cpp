#include "glyph_mesh.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/LU>

namespace telenano::viewer {
namespace {

void push(std::vector<float>& v, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  v.insert(v.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
}

GlyphMesh upload(const std::vector<float>& v) {
  GlyphMesh m;
  m.vao = gl::make_vertex_array();
  m.vertices = gl::make_buffer();
  glBindVertexArray(m.vao.get());
  glBindBuffer(GL_ARRAY_BUFFER, m.vertices.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  m.count = static_cast<GLsizei>(v.size() / 6);
  return m;
}

// The point at angle a on the unit circle at height z.
Eigen::Vector3f ring(double a, float z) {
  return {static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), z};
}

}  // namespace

GlyphMesh make_sphere_mesh() {
  std::vector<float> v;
  constexpr int stacks = 16, slices = 32;
  auto at = [](int i, int j) {
    const double th = std::numbers::pi * i / stacks, ph = 2.0 * std::numbers::pi * j / slices;
    return Eigen::Vector3f(static_cast<float>(std::sin(th) * std::cos(ph)),
                           static_cast<float>(std::sin(th) * std::sin(ph)), static_cast<float>(std::cos(th)));
  };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      for (const auto& p : {a, b, c, a, c, d}) push(v, p, p);
    }
  }
  return upload(v);
}

GlyphMesh make_cone_mesh() {
  std::vector<float> v;
  constexpr int sides = 32;
  const float s = static_cast<float>(1.0 / std::sqrt(2.0));  // slant normal of a 45-degree unit cone
  for (int j = 0; j < sides; ++j) {
    const double a0 = 2.0 * std::numbers::pi * j / sides, a1 = 2.0 * std::numbers::pi * (j + 1) / sides,
                 am = 0.5 * (a0 + a1);
    const Eigen::Vector3f p0 = ring(a0, 0.0f), p1 = ring(a1, 0.0f);
    const Eigen::Vector3f apex(0.0f, 0.0f, 1.0f);
    const Eigen::Vector3f n0(p0.x() * s, p0.y() * s, s), n1(p1.x() * s, p1.y() * s, s);
    const Eigen::Vector3f nm(static_cast<float>(std::cos(am)) * s, static_cast<float>(std::sin(am)) * s, s);
    push(v, p0, n0);
    push(v, p1, n1);
    push(v, apex, nm);
    const Eigen::Vector3f down(0.0f, 0.0f, -1.0f);
    push(v, Eigen::Vector3f::Zero(), down);
    push(v, p1, down);
    push(v, p0, down);
  }
  return upload(v);
}

GlyphMesh make_cylinder_mesh() {
  std::vector<float> v;
  constexpr int sides = 32;
  for (int j = 0; j < sides; ++j) {
    const double a0 = 2.0 * std::numbers::pi * j / sides, a1 = 2.0 * std::numbers::pi * (j + 1) / sides;
    const Eigen::Vector3f b0 = ring(a0, 0.0f), b1 = ring(a1, 0.0f), t0 = ring(a0, 1.0f), t1 = ring(a1, 1.0f);
    const Eigen::Vector3f n0 = ring(a0, 0.0f), n1 = ring(a1, 0.0f);
    // Counter-clockwise seen from outside.
    push(v, b0, n0);
    push(v, b1, n1);
    push(v, t1, n1);
    push(v, b0, n0);
    push(v, t1, n1);
    push(v, t0, n0);
  }
  return upload(v);
}

void draw_lit(const DrawContext& ctx, GLuint lit, const GlyphMesh& mesh, const Eigen::Matrix4f& model,
              const float* colour, bool xray) {
  glUseProgram(lit);
  const Eigen::Matrix3f normal_matrix = model.block<3, 3>(0, 0).inverse().transpose();
  glUniformMatrix4fv(uniform(lit, "u_model"), 1, GL_FALSE, model.data());
  glUniformMatrix3fv(uniform(lit, "u_normal_matrix"), 1, GL_FALSE, normal_matrix.data());
  glUniformMatrix4fv(uniform(lit, "u_mvp"), 1, GL_FALSE, ctx.mvp.data());
  glUniform3fv(uniform(lit, "u_colour"), 1, colour);
  glUniform3fv(uniform(lit, "u_eye"), 1, ctx.eye_G.data());
  glUniform3fv(uniform(lit, "u_light"), 1, ctx.light_G.data());
  glBindVertexArray(mesh.vao.get());
  // Closed meshes wound counter-clockwise outside: without their back faces
  // the faint pass below cannot tint a glyph with its own far side.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glUniform1f(uniform(lit, "u_alpha"), 1.0f);
  glDrawArrays(GL_TRIANGLES, 0, mesh.count);
  if (xray) {
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUniform1f(uniform(lit, "u_alpha"), kHiddenAlpha);
    glDrawArrays(GL_TRIANGLES, 0, mesh.count);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
  }
  glDisable(GL_CULL_FACE);
  glBindVertexArray(0);
}

}  // namespace telenano::viewer
