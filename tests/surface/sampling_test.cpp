#include "telenano/surface/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "telenano/core/alloc_guard.hpp"

namespace telenano::surface {
namespace {

// z = 2 + 3x - 5y + x y sampled at pixel centres (bilinear reproduces it exactly).
HeightMap bilinear_field() {
  HeightMap m = make_height_map(8, 6, 8.0, 3.0);
  for (std::size_t r = 0; r < m.yres; ++r)
    for (std::size_t c = 0; c < m.xres; ++c) {
      const double x = m.x_of_col(c), y = m.y_of_row(r);
      m.set(r, c, 2 + 3 * x - 5 * y + x * y);
    }
  return m;
}

TEST(Sampling, BilinearIsExactOnBilinearFieldsAndOrientsY) {
  const HeightMap m = bilinear_field();
  for (double x : {0.5, 1.3, 4.77, 7.5})
    for (double y : {0.25, 1.1, 2.75}) {
      const SurfaceSample s = sample_bilinear(m, x, y);
      EXPECT_NEAR(s.z, 2 + 3 * x - 5 * y + x * y, 1e-12);
      EXPECT_NEAR(s.dz_dx, 3 + y, 1e-12);
      EXPECT_NEAR(s.dz_dy, -5 + x, 1e-12);  // y upward: the sign proves the row flip
      EXPECT_NEAR(s.normal_S.norm(), 1.0, 1e-15);
      EXPECT_NEAR(s.normal_S.x() / s.normal_S.z(), -(3 + y), 1e-12);
      EXPECT_NEAR(height_bilinear(m, x, y), s.z, 1e-12);
    }
}

TEST(Sampling, BicubicIsExactOnQuadratics) {
  // 1/8 pixels: every node value is a short binary fraction, exact in a float
  // sample, so what is tested is the interpolation alone.
  HeightMap m = make_height_map(8, 8, 1.0, 1.0);
  for (std::size_t r = 0; r < 8; ++r)
    for (std::size_t c = 0; c < 8; ++c) m.set(r, c, std::pow(m.x_of_col(c), 2) + 2 * m.y_of_row(r));
  // Inside, away from the clamped border nodes.
  const SurfaceSample s = sample_bicubic(m, 0.437, 0.61);
  EXPECT_NEAR(s.z, 0.437 * 0.437 + 2 * 0.61, 1e-12);
  EXPECT_NEAR(s.dz_dx, 2 * 0.437, 1e-12);
  EXPECT_NEAR(s.dz_dy, 2.0, 1e-12);
}

// Catmull-Rom written out independently (rows by y_of_row, columns by
// x_of_col, border nodes repeated) against sample_bicubic on a rough field, in
// interior cells and in the border cells where nodes are clamped.
TEST(Sampling, BicubicMatchesCatmullRomEverywhere) {
  HeightMap m = make_height_map(11, 7, 1.1, 0.7);
  for (std::size_t r = 0; r < m.yres; ++r)
    for (std::size_t c = 0; c < m.xres; ++c) m.set(r, c, std::sin(3.1 * static_cast<double>(r * 7 + c * 13)));
  auto weights = [](double t, double w[4]) {
    w[0] = 0.5 * (-t * t * t + 2 * t * t - t);
    w[1] = 0.5 * (3 * t * t * t - 5 * t * t + 2);
    w[2] = 0.5 * (-3 * t * t * t + 4 * t * t + t);
    w[3] = 0.5 * (t * t * t - t * t);
  };
  // Node at column index i and row index j counted from the bottom (y upward).
  auto node = [&](long i, long j) {
    const long nx = static_cast<long>(m.xres), ny = static_cast<long>(m.yres);
    i = std::clamp(i, 0L, nx - 1);
    j = std::clamp(j, 0L, ny - 1);
    return m.at(static_cast<std::size_t>(ny - 1 - j), static_cast<std::size_t>(i));
  };
  int checked = 0;
  for (double x = 0.06; x < 1.05; x += 0.0371)
    for (double y = 0.06; y < 0.65; y += 0.0293) {
      const double u = x / m.dx() - 0.5, v = y / m.dy() - 0.5;
      const long i0 = std::min(static_cast<long>(u), static_cast<long>(m.xres) - 2);
      const long j0 = std::min(static_cast<long>(v), static_cast<long>(m.yres) - 2);
      double wx[4], wy[4];
      weights(u - static_cast<double>(i0), wx);
      weights(v - static_cast<double>(j0), wy);
      double z = 0.0;
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a) z += wy[b] * wx[a] * node(i0 - 1 + a, j0 - 1 + b);
      EXPECT_NEAR(sample_bicubic(m, x, y).z, z, 1e-13) << x << " " << y;
      ++checked;
    }
  EXPECT_GT(checked, 400);
}

// Second derivatives: exact on a quadratic (Catmull-Rom reproduces it), equal
// to differences of the gradient inside a cell of a rough field; the
// first-order part and height_bicubic bit for bit sample_bicubic's.
TEST(Sampling, BicubicCurvatureIsTheDerivativeOfTheGradient) {
  HeightMap q = make_height_map(8, 8, 1.0, 1.0);  // node values exact in float, as above
  for (std::size_t r = 0; r < 8; ++r)
    for (std::size_t c = 0; c < 8; ++c) {
      const double x = q.x_of_col(c), y = q.y_of_row(r);
      q.set(r, c, x * x + 3 * x * y - 0.5 * y * y + 2 * y);
    }
  const SurfaceCurvatureSample cq = sample_bicubic_curvature(q, 0.437, 0.61);
  EXPECT_NEAR(cq.d2z_dx2, 2.0, 1e-9);
  EXPECT_NEAR(cq.d2z_dxdy, 3.0, 1e-9);
  EXPECT_NEAR(cq.d2z_dy2, -1.0, 1e-9);
  HeightMap m = make_height_map(11, 7, 1.1, 0.7);
  for (std::size_t r = 0; r < m.yres; ++r)
    for (std::size_t c = 0; c < m.xres; ++c) m.set(r, c, std::sin(3.1 * static_cast<double>(r * 7 + c * 13)));
  for (double x = 0.013; x < 1.1; x += 0.0537)
    for (double y = 0.011; y < 0.7; y += 0.0419) {
      const SurfaceCurvatureSample c = sample_bicubic_curvature(m, x, y);
      const SurfaceSample s = sample_bicubic(m, x, y);
      EXPECT_EQ(c.first.z, s.z);
      EXPECT_EQ(c.first.dz_dx, s.dz_dx);
      EXPECT_EQ(c.first.dz_dy, s.dz_dy);
      EXPECT_EQ(c.first.normal_S, s.normal_S);
      EXPECT_EQ(height_bicubic(m, x, y), s.z);
      // Central differences of 1e-7 px stay inside the cell away from its edges.
      const double u = x / m.dx() - 0.5, v = y / m.dy() - 0.5;
      const double fu = u - std::floor(u), fv = v - std::floor(v);
      if (u < 0.0 || v < 0.0 || u > 10.0 || v > 6.0 || fu < 1e-3 || fu > 1 - 1e-3 || fv < 1e-3 || fv > 1 - 1e-3) continue;
      const double h = 1e-7 * m.dx();
      const SurfaceSample xp = sample_bicubic(m, x + h, y), xm = sample_bicubic(m, x - h, y);
      const SurfaceSample yp = sample_bicubic(m, x, y + h), ym = sample_bicubic(m, x, y - h);
      const double scale = 1.0 / (m.dx() * m.dy());
      EXPECT_NEAR(c.d2z_dx2, (xp.dz_dx - xm.dz_dx) / (2 * h), 1e-6 * scale) << x << " " << y;
      EXPECT_NEAR(c.d2z_dxdy, (yp.dz_dx - ym.dz_dx) / (2 * h), 1e-6 * scale) << x << " " << y;
      EXPECT_NEAR(c.d2z_dxdy, (xp.dz_dy - xm.dz_dy) / (2 * h), 1e-6 * scale) << x << " " << y;
      EXPECT_NEAR(c.d2z_dy2, (yp.dz_dy - ym.dz_dy) / (2 * h), 1e-6 * scale) << x << " " << y;
    }
}

TEST(Sampling, OutsideIsClampedFlatAndNaNIsSafe) {
  const HeightMap m = bilinear_field();
  const SurfaceSample left = sample_bilinear(m, -5.0, 1.1);
  const SurfaceSample edge = sample_bilinear(m, 0.5, 1.1);
  EXPECT_DOUBLE_EQ(left.z, edge.z);
  EXPECT_EQ(left.dz_dx, 0.0);
  const SurfaceSample far = sample_bicubic(m, 1e9, -1e9);
  EXPECT_TRUE(std::isfinite(far.z));
  const SurfaceSample nan = sample_bicubic(m, std::numeric_limits<double>::quiet_NaN(), 1.0);
  EXPECT_TRUE(std::isfinite(nan.z));
  HeightMap one = make_height_map(1, 1, 1.0, 1.0);
  one.data[0] = 4.0;
  EXPECT_EQ(sample_bicubic(one, 0.3, 0.2).z, 4.0);
  EXPECT_EQ(sample_bilinear(one, 0.3, 0.2).z, 4.0);
}

TEST(Sampling, IsAllocationFree) {
  ASSERT_TRUE(alloc_hook_installed());
  const HeightMap m = bilinear_field();
  double acc = 0.0;
  AllocationGuard guard;
  for (int i = 0; i < 1000; ++i) {
    acc += sample_bilinear(m, 0.01 * i, 0.003 * i).z + sample_bicubic(m, 0.007 * i, 0.002 * i).dz_dx;
    acc += sample(m, 1.0, 1.0, Interpolation::kBicubic).normal_S.z();
    acc += sample_bicubic_curvature(m, 0.005 * i, 0.001 * i).d2z_dxdy;
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_TRUE(std::isfinite(acc));
}

}  // namespace
}  // namespace telenano::surface
