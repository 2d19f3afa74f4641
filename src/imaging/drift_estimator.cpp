#include "telenano/imaging/drift_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/core/pair_moments.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::imaging {

namespace {

// Grids agree when their extents differ by less than this fraction (a file's
// 17 digits; a window of another size differs by far more).
constexpr double kGridTolerance = 1e-9;

using Index = std::ptrdiff_t;

// The images' overlap at an integer shift: image (r, c) meets reference
// (r + sy, c - sx), y up and rows down.
struct Overlap {
  Index r0, r1, c0, c1;  // image rows [r0, r1), columns [c0, c1)
  Index count() const noexcept { return (r1 - r0) * (c1 - c0); }
};

Overlap overlap_of(Index nx, Index ny, Index sx, Index sy) noexcept {
  return {std::max<Index>(0, -sy), std::min(ny, ny - sy), std::max<Index>(0, sx), std::min(nx, nx + sx)};
}

// The normalised cross-correlation of the two images at (sx, sy), the means
// of each over the overlap removed: 1 for identical content.
double ncc_at(const std::vector<double>& ref, const std::vector<double>& img, Index nx, Index ny, Index sx,
              Index sy) noexcept {
  const Overlap o = overlap_of(nx, ny, sx, sy);
  PairMoments m;
  for (Index r = o.r0; r < o.r1; ++r) {
    const double* irow = img.data() + r * nx;
    const double* rrow = ref.data() + (r + sy) * nx - sx;
    for (Index c = o.c0; c < o.c1; ++c) m.add(irow[c], rrow[c]);
  }
  const double vi = m.var_x(), vr = m.var_y();
  if (!(vi > 0.0) || !(vr > 0.0)) return -1.0;
  return m.cov() / std::sqrt(vi * vr);
}

// The vertex of the parabola through (-1, a), (0, b), (1, c), in (-0.5, 0.5)
// when b is the largest.
double parabola_vertex(double a, double b, double c) noexcept {
  const double curvature = a - 2.0 * b + c;
  if (!(curvature < 0.0)) return 0.0;
  return std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
}

// The samples as doubles, their mean removed (the correlation's sums then
// stay well conditioned for heights with a large offset), and that mean.
std::vector<double> centred(const surface::HeightMap& m, double& mean) {
  std::vector<double> v(m.data.begin(), m.data.end());
  mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (double& x : v) x -= mean;
  return v;
}

void check_images(const surface::HeightMap& reference, const surface::HeightMap& image, std::size_t m) {
  if (image.xres != reference.xres || image.yres != reference.yres ||
      std::abs(image.xreal - reference.xreal) > kGridTolerance * reference.xreal ||
      std::abs(image.yreal - reference.yreal) > kGridTolerance * reference.yreal) {
    throw InvalidParameter(
        "image", fmt::format("{} x {} px over {:g} x {:g} m", image.xres, image.yres, image.xreal, image.yreal),
        fmt::format("must be on the reference's grid, {} x {} px over {:g} x {:g} m", reference.xres, reference.yres,
                    reference.xreal, reference.yreal));
  }
  if (image.xres < kMinRegistrationPx || image.yres < kMinRegistrationPx) {
    throw InvalidParameter("image", fmt::format("{} x {} px", image.xres, image.yres),
                           fmt::format("needs at least {} px on each side to register", kMinRegistrationPx));
  }
  for (const surface::HeightMap* map : {&reference, &image}) {
    for (std::size_t i = 0; i < map->data.size(); ++i) {
      if (!std::isfinite(map->data[i])) {
        throw InvalidParameter(map == &image ? "image" : "reference", fmt::format("pixel {}", i),
                               "must be finite (a NaN or an infinity cannot be registered)");
      }
    }
  }
  // A third of a side at most: the overlap keeps two thirds of the pixels.
  if (m == 0 || 3 * m >= std::min(image.xres, image.yres)) {
    throw InvalidParameter("max_shift_px", static_cast<double>(m),
                           fmt::format("must be in 1 .. {} (under a third of the image's smallest side)",
                                       (std::min(image.xres, image.yres) - 1) / 3));
  }
}

// Bilinear sample of `m` at the fractional row and column (inside the
// pixel centres' hull).
double bilinear_px(const std::vector<double>& m, Index nx, double row, double col) noexcept {
  const auto r = static_cast<Index>(std::floor(row)), c = static_cast<Index>(std::floor(col));
  const double fr = row - static_cast<double>(r), fc = col - static_cast<double>(c);
  const double* p = m.data() + r * nx + c;
  const double top = p[0] + fc * (p[1] - p[0]);
  const double bottom = p[nx] + fc * (p[nx + 1] - p[nx]);
  return top + fr * (bottom - top);
}

}  // namespace

Registration register_images(const surface::HeightMap& reference, const surface::HeightMap& image,
                             std::size_t max_shift_px) {
  check_images(reference, image, max_shift_px);
  const auto nx = static_cast<Index>(image.xres), ny = static_cast<Index>(image.yres);
  const auto m = static_cast<Index>(max_shift_px);
  double ref_mean = 0.0, img_mean = 0.0;
  const std::vector<double> ref = centred(reference, ref_mean), img = centred(image, img_mean);
  const auto flat = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; });
  };
  if (flat(ref) || flat(img)) {
    throw InvalidParameter(flat(img) ? "image" : "reference", "flat", "has no relief to register");
  }
  // Every integer shift's correlation, then the best.
  const Index side = 2 * m + 1;
  std::vector<double> ncc(static_cast<std::size_t>(side * side));
  const auto at = [&](Index sx, Index sy) -> double& {
    return ncc[static_cast<std::size_t>((sy + m) * side + sx + m)];
  };
  Index bx = 0, by = 0;
  for (Index sy = -m; sy <= m; ++sy) {
    for (Index sx = -m; sx <= m; ++sx) {
      at(sx, sy) = ncc_at(ref, img, nx, ny, sx, sy);
      if (at(sx, sy) > at(bx, by)) {
        bx = sx;
        by = sy;
      }
    }
  }
  if (std::abs(bx) == m || std::abs(by) == m) {
    throw InvalidParameter("max_shift_px", static_cast<double>(m),
                           fmt::format("the correlation peaks at the search's edge ({}, {} px): the shift may be "
                                       "larger than the search",
                                       bx, by));
  }
  const double fx = static_cast<double>(bx) + parabola_vertex(at(bx - 1, by), at(bx, by), at(bx + 1, by));
  const double fy = static_cast<double>(by) + parabola_vertex(at(bx, by - 1), at(bx, by), at(bx, by + 1));
  Registration reg;
  reg.shift_x = fx * image.dx();
  reg.shift_y = fy * image.dy();
  reg.peak_correlation = at(bx, by);

  // z: the median of image - reference, the reference resampled at the
  // sub-pixel shift (robust to what differs at the edges and to noise).
  std::vector<double> diff;
  diff.reserve(image.data.size());
  for (Index r = 0; r < ny; ++r) {
    const double rr = static_cast<double>(r) + fy;
    if (rr < 0.0 || rr >= static_cast<double>(ny - 1)) continue;
    for (Index c = 0; c < nx; ++c) {
      const double rc = static_cast<double>(c) - fx;
      if (rc < 0.0 || rc >= static_cast<double>(nx - 1)) continue;
      diff.push_back(img[static_cast<std::size_t>(r * nx + c)] - bilinear_px(ref, nx, rr, rc));
    }
  }
  const auto mid = diff.begin() + static_cast<std::ptrdiff_t>(diff.size() / 2);
  std::nth_element(diff.begin(), mid, diff.end());
  reg.shift_z = *mid + img_mean - ref_mean;
  reg.overlap_px = diff.size();
  return reg;
}

DriftEstimator::DriftEstimator(const DriftEstimatorParameters& p) : p_(p) {
  for (int a = 0; a < 3; ++a) {
    require_positive("measurement_sigma", p.measurement_sigma[a]);
    require_non_negative("velocity_noise", p.velocity_noise[a]);
    require_finite("velocity_noise", p.velocity_noise[a]);
    require_finite("measurement_sigma", p.measurement_sigma[a]);
  }
  require_positive("initial_velocity_sigma", p.initial_velocity_sigma);
  require_finite("initial_velocity_sigma", p.initial_velocity_sigma);
}

void DriftEstimator::add(double t, const Vec3& displacement) {
  require_finite("t", t);
  require_finite("displacement", displacement);
  if (!measurements_.empty() && !(t > measurements_.back().t)) {
    throw InvalidParameter("t", t,
                           fmt::format("must come after the last measurement's {:g} s", measurements_.back().t));
  }
  for (std::size_t a = 0; a < 3; ++a) {
    AxisFilter& f = axes_[a];
    const double r = p_.measurement_sigma[static_cast<Index>(a)] * p_.measurement_sigma[static_cast<Index>(a)];
    const double z = displacement[static_cast<Index>(a)];
    if (measurements_.empty()) {
      f = {z, 0.0, r, 0.0, p_.initial_velocity_sigma * p_.initial_velocity_sigma};
      continue;
    }
    // Predict over dt with the constant-velocity model, the velocity's
    // random walk adding q [dt^3/3, dt^2/2; dt^2/2, dt].
    const double dt = t - measurements_.back().t, q = p_.velocity_noise[static_cast<Index>(a)];
    f.p += f.v * dt;
    f.ppp += 2.0 * dt * f.ppv + dt * dt * f.pvv + q * dt * dt * dt / 3.0;
    f.ppv += dt * f.pvv + q * dt * dt / 2.0;
    f.pvv += q * dt;
    // Update with the measured displacement (H = [1 0]).
    const double s = f.ppp + r, kp = f.ppp / s, kv = f.ppv / s, innovation = z - f.p;
    f.p += kp * innovation;
    f.v += kv * innovation;
    f.pvv -= kv * f.ppv;
    f.ppp *= 1.0 - kp;
    f.ppv *= 1.0 - kp;
  }
  measurements_.push_back({t, displacement});
}

Vec3 DriftEstimator::velocity() const noexcept { return p_.kalman ? kalman_velocity() : least_squares_velocity(); }

Vec3 DriftEstimator::displacement_at(double t) const noexcept {
  return p_.kalman ? kalman_displacement_at(t) : least_squares_displacement_at(t);
}

Vec3 DriftEstimator::kalman_velocity() const noexcept {
  if (measurements_.size() < 2) return Vec3::Zero();
  return {axes_[0].v, axes_[1].v, axes_[2].v};
}

Vec3 DriftEstimator::kalman_displacement_at(double t) const noexcept {
  if (measurements_.empty()) return Vec3::Zero();
  const double dt = t - measurements_.back().t;
  const Vec3 v = kalman_velocity();
  return Vec3(axes_[0].p, axes_[1].p, axes_[2].p) + v * dt;
}

Vec3 DriftEstimator::kalman_velocity_sigma() const noexcept {
  return {std::sqrt(axes_[0].pvv), std::sqrt(axes_[1].pvv), std::sqrt(axes_[2].pvv)};
}

Vec3 DriftEstimator::kalman_displacement_sigma_at(double t) const noexcept {
  if (measurements_.empty()) return Vec3::Zero();
  const double dt = t - measurements_.back().t;
  Vec3 s;
  for (std::size_t a = 0; a < 3; ++a) {
    const AxisFilter& f = axes_[a];
    const double q = p_.velocity_noise[static_cast<Index>(a)];
    s[static_cast<Index>(a)] =
        std::sqrt(std::max(0.0, f.ppp + 2.0 * dt * f.ppv + dt * dt * f.pvv + q * dt * dt * dt / 3.0));
  }
  return s;
}

Vec3 DriftEstimator::least_squares_velocity() const noexcept { return least_squares().velocity; }

Vec3 DriftEstimator::least_squares_displacement_at(double t) const noexcept {
  const LeastSquares f = least_squares();
  return f.mean_displacement + f.velocity * (t - f.mean_t);
}

DriftEstimator::LeastSquares DriftEstimator::least_squares() const noexcept {
  LeastSquares f;
  if (measurements_.empty()) return f;
  const auto n = static_cast<double>(measurements_.size());
  for (const DriftMeasurement& d : measurements_) {
    f.mean_t += d.t;
    f.mean_displacement += d.displacement;
  }
  f.mean_t /= n;
  f.mean_displacement /= n;
  if (measurements_.size() < 2) return f;
  double stt = 0.0;
  Vec3 stx = Vec3::Zero();
  for (const DriftMeasurement& d : measurements_) {
    stt += (d.t - f.mean_t) * (d.t - f.mean_t);
    stx += (d.t - f.mean_t) * (d.displacement - f.mean_displacement);
  }
  f.velocity = stx / stt;
  return f;
}

}  // namespace telenano::imaging
