#include "object_markers.hpp"

#include <cmath>

#include "shader_sources.hpp"

namespace telenano::viewer {
namespace {

// S -> G as a matrix: translation and the frame's scales (1/L laterally,
// z_scale vertically).
Eigen::Matrix4d frame_matrix(const DisplayFrame& frame) noexcept {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = m(1, 1) = 1.0 / frame.length;
  m(2, 2) = frame.z_scale();
  m.block<3, 1>(0, 3) = frame.to_G(Vec3::Zero());
  return m;
}

}  // namespace

Eigen::Matrix4f sphere_model(const DisplayFrame& frame, const Vec3& c_S, double radius) noexcept {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) *= radius;
  m.block<3, 1>(0, 3) = c_S;
  return (frame_matrix(frame) * m).cast<float>();
}

Eigen::Matrix4f tube_model(const DisplayFrame& frame, const Vec3& a_S, const Vec3& b_S, double radius) noexcept {
  const Vec3 axis = b_S - a_S;
  const double length = axis.norm();
  if (!(length > 0.0)) return Eigen::Matrix4f::Zero();
  const Vec3 k = axis / length;
  const Vec3 helper = std::abs(k.z()) < 0.9 ? Vec3{0.0, 0.0, 1.0} : Vec3{1.0, 0.0, 0.0};
  const Vec3 e1 = helper.cross(k).normalized();
  const Vec3 e2 = k.cross(e1);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = radius * e1;
  m.block<3, 1>(0, 1) = radius * e2;
  m.block<3, 1>(0, 2) = axis;
  m.block<3, 1>(0, 3) = a_S;
  return (frame_matrix(frame) * m).cast<float>();
}

ObjectMarkers::ObjectMarkers()
    : lit_(gl::make_program(shaders::kMarker)), sphere_(make_sphere_mesh()), tube_(make_cylinder_mesh()) {}

void ObjectMarkers::draw(const DrawContext& ctx, const std::vector<ObjectGlyph>& objects, bool view_2d) {
  if (objects.empty()) return;
  if (view_2d) glDisable(GL_DEPTH_TEST);
  for (const ObjectGlyph& o : objects) {
    if (!(o.a_S.allFinite() && o.b_S.allFinite() && std::isfinite(o.radius) && o.radius > 0.0)) continue;
    const float* colour = o.highlighted ? kHighlightColour : kObjectColour;
    draw_lit(ctx, lit_.get(), sphere_, sphere_model(ctx.frame, o.a_S, o.radius), colour, !view_2d);
    if (o.b_S != o.a_S) {
      draw_lit(ctx, lit_.get(), sphere_, sphere_model(ctx.frame, o.b_S, o.radius), colour, !view_2d);
      draw_lit(ctx, lit_.get(), tube_, tube_model(ctx.frame, o.a_S, o.b_S, o.radius), colour, !view_2d);
    }
  }
  glEnable(GL_DEPTH_TEST);
}

}  // namespace telenano::viewer
