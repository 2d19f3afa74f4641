#include "telenano/viewer/tip_glyphs.hpp"

#include <algorithm>
#include <cmath>

namespace telenano::viewer {

double cone_length(const ForceGlyph& glyph, double magnitude) noexcept {
  if (!std::isfinite(magnitude) || !(glyph.floor > 0.0) || !(glyph.full_scale > glyph.floor)) return 0.0;
  if (magnitude < glyph.floor) return 0.0;
  if (glyph.scale == ForceScale::kLog) {
    const double s = std::log(magnitude / glyph.floor) / std::log(glyph.full_scale / glyph.floor);
    return kConeMinLength + (kConeMaxLength - kConeMinLength) * std::clamp(s, 0.0, 1.0);
  }
  return kConeMaxLength * std::min(magnitude / glyph.full_scale, 1.0);
}

Cone force_cone(const Vec3& ball_G, const Vec3& f_T_S, const ForceGlyph& glyph) noexcept {
  Cone c;
  const double magnitude = f_T_S.norm();
  const double length = cone_length(glyph, magnitude);
  if (!(length > 0.0)) return c;
  const Vec3 d = f_T_S / magnitude;  // G's axes are S's: the direction carries over unscaled
  c.visible = true;
  c.base_radius = kConeBaseRatio * length;
  const double near = kBallRadius + kConeGap;
  if (d.z() >= 0.0) {
    c.base_G = ball_G + near * d;
    c.apex_G = ball_G + (near + length) * d;
  } else {
    c.apex_G = ball_G - near * d;
    c.base_G = ball_G - (near + length) * d;
  }
  return c;
}

TipLines tip_lines(const DisplayFrame& frame, const Vec3& ball_G, double surface_z_G, double floor_z_G) noexcept {
  TipLines t;
  auto add = [&](const Vec3& a, const Vec3& b, LineKind k) {
    if ((b - a).norm() > 1e-9) t.segments[static_cast<std::size_t>(t.count++)] = {a, b, k};
  };
  const double x0 = -frame.half_x(), y0 = -frame.half_y();  // the axes' corner, S origin
  const Vec3& p = ball_G;
  add(p, {p.x(), p.y(), surface_z_G}, LineKind::kToSurface);
  const Vec3 on_xz{p.x(), y0, p.z()};  // in the vertical plane of the x axis
  add(p, on_xz, LineKind::kToAxis);
  add(on_xz, {p.x(), y0, floor_z_G}, LineKind::kToAxis);
  add(on_xz, {x0, y0, p.z()}, LineKind::kToAxis);
  const Vec3 on_yz{x0, p.y(), p.z()};  // in the vertical plane of the y axis
  add(p, on_yz, LineKind::kToAxis);
  add(on_yz, {x0, p.y(), floor_z_G}, LineKind::kToAxis);
  return t;
}

}  // namespace telenano::viewer
