#include "tip_markers.hpp"

#include <cmath>
#include <tuple>
#include <vector>

#include <Eigen/Geometry>

#include "shader_sources.hpp"

namespace telenano::viewer {
namespace {

constexpr double kDotPeriod = 0.016;  // dotted-line period [G units]
constexpr std::size_t kMaxSegments = std::tuple_size_v<decltype(TipLines::segments)>;

}  // namespace

TipMarkers::TipMarkers()
    : lit_(gl::make_program(shaders::kMarker)),
      dotted_(gl::make_program(shaders::kDottedLine)),
      sphere_(make_sphere_mesh()),
      cone_(make_cone_mesh()),
      line_vao_(gl::make_vertex_array()),
      line_vertices_(gl::make_buffer()) {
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

void TipMarkers::draw_ball(const DrawContext& ctx, const Vec3& centre_G, double radius, bool in_contact) {
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  model.block<3, 3>(0, 0) *= static_cast<float>(radius);
  model.block<3, 1>(0, 3) = centre_G.cast<float>();
  draw_lit(ctx, lit_.get(), sphere_, model, in_contact ? kBallContact : kBallFree, true);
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
  draw_lit(ctx, lit_.get(), cone_, model, kConeColour, true);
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
