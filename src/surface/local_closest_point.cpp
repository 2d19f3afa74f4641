#include "telenano/surface/local_closest_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace telenano::surface {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The point below replaces the tracked closest point only when it is closer
// by more than this [m]: on a terrace the two are the same point and differ
// by round-off and by the search's 1e-4 px lateral tolerance (~1e-18 m in
// distance); 1e-15 m is 1 % of the slave's gap tolerance, so the choice it
// skips cannot change a gap by more than that.
constexpr double kCandidateMargin = 1e-15;

// Newton step (dx, dy) [m] towards the minimum of |centre - q(x, y)|^2 / 2
// from the surface sample `sm` at (x, y). The Hessian keeps the curvature
// term -rz z'' that Gauss-Newton drops: near an edge whose radius of
// curvature is below the distance to the centre (a 5 nm edge seen from a
// 30 nm sphere) Gauss-Newton overshoots and oscillates, Newton converges
// quadratically. Where that Hessian is not positive definite (a concave
// surface, where the distance has no minimum) the Gauss-Newton step is taken.
void newton_step(const SurfaceCurvatureSample& sm, double x, double y, const Vec3& centre, double& dx,
                 double& dy) noexcept {
  const double rx = centre.x() - x, ry = centre.y() - y, rz = centre.z() - sm.first.z;
  const double zx = sm.first.dz_dx, zy = sm.first.dz_dy;
  double a11 = 1.0 + zx * zx - rz * sm.d2z_dx2, a12 = zx * zy - rz * sm.d2z_dxdy, a22 = 1.0 + zy * zy - rz * sm.d2z_dy2;
  double det = a11 * a22 - a12 * a12;
  if (!(a11 > 0.0 && det > 0.0)) {
    a11 = 1.0 + zx * zx;
    a12 = zx * zy;
    a22 = 1.0 + zy * zy;
    det = a11 * a22 - a12 * a12;
  }
  const double b1 = rx + zx * rz, b2 = ry + zy * rz;
  const double inv_det = 1.0 / det;
  dx = (a22 * b1 - a12 * b2) * inv_det;
  dy = (a11 * b2 - a12 * b1) * inv_det;
}

}  // namespace

LocalClosestPoint local_closest_point_to_sphere(const HeightMap& map, const Vec3& centre, double R,
                                                const LocalSearchOptions& options, ClosestPointWarmStart& s) noexcept {
  LocalClosestPoint out;
  const double xmax = map.xreal, ymax = map.yreal;
  const double pixel = std::min(map.dx(), map.dy());
  // Iterate until the next step would be below 1e-4 px, and stay (that step
  // is not taken: the distance is stationary at the minimum, so that lateral
  // error costs ~1e-4 px^2 x curvature); accept a last step below 1e-2 px.
  const double tol = 1e-4 * pixel;
  const double accept = 1e-2 * pixel;
  const double max_step = 4.0 * std::max(map.dx(), map.dy());
  // Clamps a step to max_step; returns its squared length before [m^2] (the
  // square root is only needed to clamp).
  auto clamped_step = [&](double& dx, double& dy) {
    const double len2 = dx * dx + dy * dy;
    if (len2 > max_step * max_step) {
      const double scale = max_step / std::sqrt(len2);
      dx *= scale;
      dy *= scale;
    }
    return len2;
  };
  auto sample = [&](double x, double y) {
    ++out.samples;
    return sample_bicubic_curvature(map, x, y);
  };
  // Newton from (x, y), whose sample `sm` holds when `have` (else taken
  // here); leaves the last sample in `sm` and returns the distance.
  auto refine = [&](double x, double y, int iterations, SurfaceCurvatureSample& sm, bool have, Vec3& q,
                    bool& converged) {
    converged = false;
    if (!have) sm = sample(x, y);
    for (int i = 0; i < iterations; ++i) {
      double dx = 0.0, dy = 0.0;
      newton_step(sm, x, y, centre, dx, dy);
      const double len2 = clamped_step(dx, dy);
      if (len2 < tol * tol) {
        converged = true;
        break;
      }
      x = std::clamp(x + dx, 0.0, xmax);
      y = std::clamp(y + dy, 0.0, ymax);
      sm = sample(x, y);
      converged = len2 < accept * accept;
    }
    q = Vec3(x, y, sm.first.z);
    return (centre - q).norm();
  };
  // Warm start: the last closest point moved with the sphere. With the last
  // sample at hand, one Newton step from it towards the new centre (second
  // order in the motion; the sample may be stale if the map changed, but it
  // only places the start); else shifted by the sphere's motion (exact on a
  // plane).
  double x0 = centre.x(), y0 = centre.y();
  bool started_below = false;
  if (s.have_point) {
    double dx = centre.x() - s.centre_S.x(), dy = centre.y() - s.centre_S.y();
    if (s.q_sample_valid) {
      newton_step(s.q_sample, s.q_S.x(), s.q_S.y(), centre, dx, dy);
      clamped_step(dx, dy);
    }
    x0 = std::clamp(s.q_S.x() + dx, 0.0, xmax);
    y0 = std::clamp(s.q_S.y() + dy, 0.0, ymax);
    // Within the search tolerance of the point below (a terrace), start
    // there: one sample then serves both candidates.
    started_below = std::abs(x0 - centre.x()) <= tol && std::abs(y0 - centre.y()) <= tol;
    if (started_below) {
      x0 = centre.x();
      y0 = centre.y();
    }
  }
  SurfaceCurvatureSample sm_below;
  bool have_below = started_below;
  if (have_below) sm_below = sample(centre.x(), centre.y());
  // The height below bounds the gap and is the second candidate; alone it
  // needs no derivatives (bit for bit the sample's height).
  double z_below = have_below ? sm_below.first.z : height_bicubic(map, centre.x(), centre.y());
  const double clearance = centre.z() - z_below - R;
  if (clearance > options.near_field) {
    // Far above: the vertical clearance bounds the gap from above and the
    // forces are nil there; keep the point below as the next warm start.
    if (!have_below) sm_below = sample(centre.x(), centre.y());
    s.q_S = Vec3(centre.x(), centre.y(), z_below);
    s.q_sample = sm_below;
    s.q_sample_valid = true;
    s.have_point = true;
    s.centre_S = centre;
    out.q_S = s.q_S;
    out.normal_S = sm_below.first.normal_S;
    out.separation = clearance;
    return out;
  }
  Vec3 q = Vec3::Zero();
  SurfaceCurvatureSample sm;
  bool converged = false;
  double dist = kInf;
  if (s.have_point) {
    if (started_below) sm = sm_below;
    dist = refine(x0, y0, options.iterations, sm, started_below, q, converged);
  }
  // Second candidate: the point straight below (a feature may have come closer).
  const Vec3 q_below(centre.x(), centre.y(), z_below);
  if (!started_below && (centre - q_below).norm() < dist - kCandidateMargin) {
    if (!have_below) {
      sm_below = sample(centre.x(), centre.y());
      have_below = true;
    }
    sm = sm_below;
    dist = refine(centre.x(), centre.y(), options.iterations, sm, true, q, converged);
  }
  // Slow convergence gets a second round from where the first stopped
  // before the global search.
  if (!converged && s.have_point) {
    Vec3 q2 = q;
    SurfaceCurvatureSample sm2 = sm;
    const double d2 = refine(q.x(), q.y(), 2 * options.iterations, sm2, true, q2, converged);
    if (d2 <= dist) {
      q = q2;
      sm = sm2;
      dist = d2;
    }
  }
  Vec3 n = sm.first.normal_S;
  s.q_sample_valid = true;
  if (!converged || !s.have_point) {
    const ClosestPoint cp = closest_point_to_sphere(map, centre, R, options.global);
    out.global_search = true;
    if (cp.distance <= dist || !converged) {
      q = cp.q_S;
      n = cp.normal_S;
      dist = cp.distance;
      s.q_sample_valid = false;
    }
  }
  s.q_S = q;
  s.q_sample = sm;
  s.have_point = true;
  s.centre_S = centre;
  out.q_S = q;
  out.normal_S = n;
  out.separation = centre.z() >= z_below ? dist - R : -dist - R;
  return out;
}

}  // namespace telenano::surface
