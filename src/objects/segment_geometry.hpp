// Closest points of points and segments in 3-D, for the objects' contacts
// and overlaps (a sphere is a segment of length 0). Real-time safe.
#pragma once

#include <algorithm>

#include "telenano/core/math.hpp"

namespace telenano::objects::geometry {

// The point of segment a..b nearest p [m].
inline Vec3 closest_on_segment(const Vec3& a, const Vec3& b, const Vec3& p) noexcept {
  const Vec3 u = b - a;
  const double L2 = u.squaredNorm();
  if (!(L2 > 0.0)) return a;
  const double s = std::clamp((p - a).dot(u) / L2, 0.0, 1.0);
  return a + s * u;
}

struct SegmentPair {
  Vec3 p = Vec3::Zero();  // on the first segment [m]
  Vec3 q = Vec3::Zero();  // on the second [m]
};

// The closest points of segments p0..p1 and q0..q1: the parameters clamped
// to [0, 1] in turn (parallel segments: any s will do; it starts from s = 0).
inline SegmentPair closest_between_segments(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) noexcept {
  const Vec3 u = p1 - p0, v = q1 - q0, w = p0 - q0;
  const double a = u.squaredNorm(), b = u.dot(v), c = v.squaredNorm(), d = u.dot(w), e = v.dot(w);
  double s = 0.0, t = 0.0;
  if (a == 0.0 && c == 0.0) return {p0, q0};
  if (a == 0.0) {
    t = std::clamp(e / c, 0.0, 1.0);
  } else if (c == 0.0) {
    s = std::clamp(-d / a, 0.0, 1.0);
  } else {
    const double denom = a * c - b * b;
    if (denom > 1e-12 * a * c) s = std::clamp((b * e - c * d) / denom, 0.0, 1.0);
    t = (b * s + e) / c;
    if (t < 0.0 || t > 1.0) {
      t = std::clamp(t, 0.0, 1.0);
      s = std::clamp((b * t - d) / a, 0.0, 1.0);
    }
  }
  return {p0 + s * u, q0 + t * v};
}

}  // namespace telenano::objects::geometry
