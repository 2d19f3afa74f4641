#include "tip_markers.hpp"

#include <cmath>
#include <tuple>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "shader_sources.hpp"

namespace telenano::viewer {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDotPeriod = 0.016;  // dotted-line period [G units]
constexpr float kHiddenAlpha = 0.4f;  // opacity of the glyphs' hidden parts [-]
constexpr std::size_t kMaxSegments = std::tuple_size_v<decltype(TipLines::segments)>;

void push(std::vector<float>& v, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  v.insert(v.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
}

// Unit sphere, 16 stacks x 32 slices, position = normal.
std::vector<float> sphere_triangles() {
  std::vector<float> v;
  constexpr int stacks = 16, slices = 32;
  auto at = [](int i, int j) {
    const double th = kPi * i / stacks, ph = 2.0 * kPi * j / slices;
    return Eigen::Vector3f(static_cast<float>(std::sin(th) * std::cos(ph)),
                           static_cast<float>(std::sin(th) * std::sin(ph)), static_cast<float>(std::cos(th)));
  };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      for (const auto& p : {a, b, c, a, c, d}) push(v, p, p);
    }
  }
  return v;
}

// Unit cone: base disc of radius 1 at z = 0, apex at z = 1, 32 sides.
std::vector<float> cone_triangles() {
  std::vector<float> v;
  constexpr int sides = 32;
  const float s = static_cast<float>(1.0 / std::sqrt(2.0));  // slant normal of a 45-degree unit cone
  for (int j = 0; j < sides; ++j) {
    const double a0 = 2.0 * kPi * j / sides, a1 = 2.0 * kPi * (j + 1) / sides, am = 0.5 * (a0 + a1);
    const Eigen::Vector3f p0(static_cast<float>(std::cos(a0)), static_cast<float>(std::sin(a0)), 0.0f);
    const Eigen::Vector3f p1(static_cast<float>(std::cos(a1)), static_cast<float>(std::sin(a1)), 0.0f);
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
  return v;
}

void upload_mesh(GLuint vao, GLuint vbo, const std::vector<float>& v) {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

}  // namespace

TipMarkers::TipMarkers()
    : lit_(gl::make_program(shaders::kMarker)),
      dotted_(gl::make_program(shaders::kDottedLine)),
      line_vao_(gl::make_vertex_array()),
      line_vertices_(gl::make_buffer()) {
  for (auto [mesh, data] : {std::pair{&sphere_, sphere_triangles()}, std::pair{&cone_, cone_triangles()}}) {
    mesh->vao = gl::make_vertex_array();
    mesh->vertices = gl::make_buffer();
    upload_mesh(mesh->vao.get(), mesh->vertices.get(), data);
    mesh->count = static_cast<GLsizei>(data.size() / 6);
  }
  glBindVertexArray(line_vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, line_vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sizeof(float) * 4 * 2 * kMaxSegments), nullptr,
               GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 4 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

void TipMarkers::draw_mesh(const DrawContext& ctx, const Mesh& mesh, const Eigen::Matrix4f& model,
                           const float* colour) {
  const GLuint p = lit_.get();
  glUseProgram(p);
  const Eigen::Matrix3f normal_matrix = model.block<3, 3>(0, 0).inverse().transpose();
  glUniformMatrix4fv(uniform(p, "u_model"), 1, GL_FALSE, model.data());
  glUniformMatrix3fv(uniform(p, "u_normal_matrix"), 1, GL_FALSE, normal_matrix.data());
  glUniformMatrix4fv(uniform(p, "u_mvp"), 1, GL_FALSE, ctx.mvp.data());
  glUniform3fv(uniform(p, "u_colour"), 1, colour);
  glUniform3fv(uniform(p, "u_eye"), 1, ctx.eye_G.data());
  glUniform3fv(uniform(p, "u_light"), 1, ctx.light_G.data());
  glBindVertexArray(mesh.vao.get());
  // Closed meshes wound counter-clockwise outside: without their back faces
  // the faint pass below cannot tint a glyph with its own far side.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glUniform1f(uniform(p, "u_alpha"), 1.0f);
  glDrawArrays(GL_TRIANGLES, 0, mesh.count);
  // The tip in a dent or behind a feature stays visible: what the surface
  // hides is drawn again, faintly, over it (an X-ray view of the glyph).
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glUniform1f(uniform(p, "u_alpha"), kHiddenAlpha);
  glDrawArrays(GL_TRIANGLES, 0, mesh.count);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(0);
}

void TipMarkers::draw_ball(const DrawContext& ctx, const Vec3& centre_G, double radius, bool in_contact) {
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  model.block<3, 3>(0, 0) *= static_cast<float>(radius);
  model.block<3, 1>(0, 3) = centre_G.cast<float>();
  draw_mesh(ctx, sphere_, model, in_contact ? kBallContact : kBallFree);
}

void TipMarkers::draw_cone(const DrawContext& ctx, const Cone& cone) {
  if (!cone.visible) return;
  const Vec3 axis = cone.apex_G - cone.base_G;
  const Vec3 k = axis.normalized();
  const Vec3 helper = std::abs(k.z()) < 0.9 ? Vec3{0.0, 0.0, 1.0} : Vec3{1.0, 0.0, 0.0};
  const Vec3 e1 = helper.cross(k).normalized();
  const Vec3 e2 = k.cross(e1);
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  model.block<3, 1>(0, 0) = (cone.base_radius * e1).cast<float>();
  model.block<3, 1>(0, 1) = (cone.base_radius * e2).cast<float>();
  model.block<3, 1>(0, 2) = axis.cast<float>();
  model.block<3, 1>(0, 3) = cone.base_G.cast<float>();
  draw_mesh(ctx, cone_, model, kConeColour);
}

void TipMarkers::draw_lines(const DrawContext& ctx, const TipLines& lines) {
  if (lines.count == 0) return;
  float v[4 * 2 * kMaxSegments];
  for (int s = 0; s < lines.count; ++s) {
    const Segment& seg = lines.segments[static_cast<std::size_t>(s)];
    float* out = v + 8 * s;
    const float length = static_cast<float>((seg.b_G - seg.a_G).norm());
    out[0] = static_cast<float>(seg.a_G.x());
    out[1] = static_cast<float>(seg.a_G.y());
    out[2] = static_cast<float>(seg.a_G.z());
    out[3] = 0.0f;
    out[4] = static_cast<float>(seg.b_G.x());
    out[5] = static_cast<float>(seg.b_G.y());
    out[6] = static_cast<float>(seg.b_G.z());
    out[7] = length;
  }
  glBindBuffer(GL_ARRAY_BUFFER, line_vertices_.get());
  glBufferSubData(GL_ARRAY_BUFFER, 0,
                  static_cast<GLsizeiptr>(sizeof(float) * 8 * static_cast<std::size_t>(lines.count)), v);
  const GLuint p = dotted_.get();
  glUseProgram(p);
  glUniformMatrix4fv(uniform(p, "u_mvp"), 1, GL_FALSE, ctx.mvp.data());
  glUniform1f(uniform(p, "u_dash"), static_cast<float>(kDotPeriod));
  glBindVertexArray(line_vao_.get());
  for (int s = 0; s < lines.count; ++s) {
    const bool surface = lines.segments[static_cast<std::size_t>(s)].kind == LineKind::kToSurface;
    glUniform3fv(uniform(p, "u_colour"), 1, surface ? kSurfaceLine : kAxisLine);
    glDrawArrays(GL_LINES, 2 * s, 2);
  }
  glBindVertexArray(0);
}

}  // namespace telenano::viewer
