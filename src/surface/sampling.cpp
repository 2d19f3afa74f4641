#include "telenano/surface/sampling.hpp"

#include <cmath>

namespace telenano::surface {
namespace {

// Grid coordinate along one axis: the cell index i0 (so that i0 and i0+1 are
// valid nodes), the fraction t in [0, 1] and whether the point was clamped.
struct Axis {
  std::size_t i0;
  double t;
  bool clamped;
};

inline Axis axis(double pos, double step, std::size_t n) noexcept {
  double u = pos / step - 0.5;
  const double last = static_cast<double>(n - 1);
  bool clamped = false;
  if (!(u > 0.0)) {  // also catches NaN
    u = 0.0;
    clamped = pos / step - 0.5 < 0.0 || std::isnan(pos);
  } else if (u > last) {
    u = last;
    clamped = true;
  }
  if (n == 1) return {0, 0.0, true};
  auto i0 = static_cast<std::size_t>(u);
  if (i0 > n - 2) i0 = n - 2;
  return {i0, u - static_cast<double>(i0), clamped};
}

inline Vec3 normal_from(double gx, double gy) noexcept {
  const double inv = 1.0 / std::sqrt(gx * gx + gy * gy + 1.0);
  return {-gx * inv, -gy * inv, inv};
}

// Node (column i, row-from-bottom j) clamped into the grid.
inline double node(const HeightMap& m, std::ptrdiff_t i, std::ptrdiff_t j) noexcept {
  const auto nx = static_cast<std::ptrdiff_t>(m.xres);
  const auto ny = static_cast<std::ptrdiff_t>(m.yres);
  i = i < 0 ? 0 : (i >= nx ? nx - 1 : i);
  j = j < 0 ? 0 : (j >= ny ? ny - 1 : j);
  return m.data[static_cast<std::size_t>((ny - 1 - j) * nx + i)];
}

// Catmull-Rom weights and their derivatives for fraction t.
inline void cubic_weights(double t, double w[4], double dw[4]) noexcept {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2.0 * t2 - t);
  w[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
  w[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
  dw[0] = 0.5 * (-3.0 * t2 + 4.0 * t - 1.0);
  dw[1] = 0.5 * (9.0 * t2 - 10.0 * t);
  dw[2] = 0.5 * (-9.0 * t2 + 8.0 * t + 1.0);
  dw[3] = 0.5 * (3.0 * t2 - 2.0 * t);
}

}  // namespace

double height_bilinear(const HeightMap& m, double x, double y) noexcept {
  const Axis ax = axis(x, m.dx(), m.xres);
  const Axis ay = axis(y, m.dy(), m.yres);
  const std::size_t i1 = m.xres > 1 ? ax.i0 + 1 : 0;
  const std::size_t r0 = m.yres - 1 - ay.i0;        // top-first row of node j0
  const std::size_t r1 = m.yres > 1 ? r0 - 1 : r0;  // row of node j0 + 1 (above)
  const Sample* row0 = m.data.data() + r0 * m.xres;
  const Sample* row1 = m.data.data() + r1 * m.xres;
  const double a = row0[ax.i0] + ax.t * (row0[i1] - row0[ax.i0]);
  const double b = row1[ax.i0] + ax.t * (row1[i1] - row1[ax.i0]);
  return a + ay.t * (b - a);
}

SurfaceSample sample_bilinear(const HeightMap& m, double x, double y) noexcept {
  const double dx = m.dx(), dy = m.dy();
  const Axis ax = axis(x, dx, m.xres);
  const Axis ay = axis(y, dy, m.yres);
  const std::size_t i1 = m.xres > 1 ? ax.i0 + 1 : 0;
  const std::size_t r0 = m.yres - 1 - ay.i0;
  const std::size_t r1 = m.yres > 1 ? r0 - 1 : r0;
  const Sample* row0 = m.data.data() + r0 * m.xres;
  const Sample* row1 = m.data.data() + r1 * m.xres;
  const double z00 = row0[ax.i0], z10 = row0[i1], z01 = row1[ax.i0], z11 = row1[i1];
  const double a = z00 + ax.t * (z10 - z00);
  const double b = z01 + ax.t * (z11 - z01);
  SurfaceSample s;
  s.z = a + ay.t * (b - a);
  s.dz_dx = ax.clamped ? 0.0 : ((1.0 - ay.t) * (z10 - z00) + ay.t * (z11 - z01)) / dx;
  s.dz_dy = ay.clamped ? 0.0 : (b - a) / dy;
  s.normal_S = normal_from(s.dz_dx, s.dz_dy);
  return s;
}

namespace {

// Second derivatives of the Catmull-Rom weights.
inline void cubic_second_weights(double t, double ddw[4]) noexcept {
  ddw[0] = 0.5 * (-6.0 * t + 4.0);
  ddw[1] = 0.5 * (18.0 * t - 10.0);
  ddw[2] = 0.5 * (-18.0 * t + 8.0);
  ddw[3] = 0.5 * (6.0 * t - 2.0);
}

// The bicubic sums over the 4 x 4 nodes around (x, y): the height (Order 0),
// with the gradient (1), and with the three second derivatives (2). Each
// order adds sums and leaves the lower ones term for term as they are, so
// the height and gradient agree bit for bit across the three.
template <int Order>
SurfaceSample bicubic(const HeightMap& m, double x, double y, double* second) noexcept {
  const double dx = m.dx(), dy = m.dy();
  const Axis ax = axis(x, dx, m.xres);
  const Axis ay = axis(y, dy, m.yres);
  double wx[4], dwx[4], wy[4], dwy[4], ddwx[4] = {}, ddwy[4] = {};
  cubic_weights(ax.t, wx, dwx);
  cubic_weights(ay.t, wy, dwy);
  if constexpr (Order >= 2) {
    cubic_second_weights(ax.t, ddwx);
    cubic_second_weights(ay.t, ddwy);
  }
  double z = 0.0, gu = 0.0, gv = 0.0, huu = 0.0, huv = 0.0, hvv = 0.0;
  const auto i0 = static_cast<std::ptrdiff_t>(ax.i0);
  const auto j0 = static_cast<std::ptrdiff_t>(ay.i0);
  auto add_row = [&](int b, const auto* v) {  // v: 4 nodes, float samples or doubles
    double row = 0.0, drow = 0.0, ddrow = 0.0;
    for (int a = 0; a < 4; ++a) {
      row += wx[a] * v[a];
      if constexpr (Order >= 1) drow += dwx[a] * v[a];
      if constexpr (Order >= 2) ddrow += ddwx[a] * v[a];
    }
    z += wy[b] * row;
    if constexpr (Order >= 1) {
      gu += wy[b] * drow;
      gv += dwy[b] * row;
    }
    if constexpr (Order >= 2) {
      huu += wy[b] * ddrow;
      huv += dwy[b] * drow;
      hvv += ddwy[b] * row;
    }
  };
  if (ax.i0 >= 1 && ax.i0 + 2 < m.xres && ay.i0 >= 1 && ay.i0 + 2 < m.yres) {
    // All 16 nodes inside the grid (every cell but the border ones): read the
    // rows directly instead of clamping each node.
    const auto nx = static_cast<std::ptrdiff_t>(m.xres);
    const Sample* bottom = m.data.data() + (static_cast<std::ptrdiff_t>(m.yres) - j0) * nx + (i0 - 1);
    for (int b = 0; b < 4; ++b) add_row(b, bottom - b * nx);
  } else {
    for (int b = 0; b < 4; ++b) {
      double v[4];
      for (int a = 0; a < 4; ++a) v[a] = node(m, i0 - 1 + a, j0 - 1 + b);
      add_row(b, v);
    }
  }
  SurfaceSample s;
  s.z = z;
  if constexpr (Order >= 1) {
    s.dz_dx = ax.clamped ? 0.0 : gu / dx;
    s.dz_dy = ay.clamped ? 0.0 : gv / dy;
    s.normal_S = normal_from(s.dz_dx, s.dz_dy);
  }
  if constexpr (Order >= 2) {
    const double inv_dx = 1.0 / dx, inv_dy = 1.0 / dy;
    second[0] = ax.clamped ? 0.0 : huu * inv_dx * inv_dx;
    second[1] = ax.clamped || ay.clamped ? 0.0 : huv * inv_dx * inv_dy;
    second[2] = ay.clamped ? 0.0 : hvv * inv_dy * inv_dy;
  }
  return s;
}

}  // namespace

SurfaceSample sample_bicubic(const HeightMap& m, double x, double y) noexcept { return bicubic<1>(m, x, y, nullptr); }

double height_bicubic(const HeightMap& m, double x, double y) noexcept { return bicubic<0>(m, x, y, nullptr).z; }

SurfaceCurvatureSample sample_bicubic_curvature(const HeightMap& m, double x, double y) noexcept {
  double second[3];
  SurfaceCurvatureSample s;
  s.first = bicubic<2>(m, x, y, second);
  s.d2z_dx2 = second[0];
  s.d2z_dxdy = second[1];
  s.d2z_dy2 = second[2];
  return s;
}

SurfaceSample sample(const HeightMap& map, double x, double y, Interpolation how) noexcept {
  return how == Interpolation::kBicubic ? sample_bicubic(map, x, y) : sample_bilinear(map, x, y);
}

}  // namespace telenano::surface
