// Each grain's apex (sub-pixel quadratic fit), local substrate (ring
// median) and apparent width (detect_steps.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "detect_steps.hpp"

namespace telenano::objects::detail {
namespace {

// A grain's margin: how far beyond its pixels the particle's foot may reach
// [px], and the width of the ring outside it [px].
constexpr std::size_t kRingWidthPx = 2;
std::size_t margin_px_apex(std::size_t pixels) {
  const double equivalent_radius = std::sqrt(static_cast<double>(pixels) / 3.14159265358979323846);
  return 2 + static_cast<std::size_t>(std::ceil(0.1 * equivalent_radius));
}

double median_apex(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// One quadratic fit centred on (row, col): the vertex offset and height;
// false when the fit has no maximum.
bool fit_once_apex(const surface::HeightMap& m, std::size_t row, std::size_t col, int half, double& du, double& dv,
                   double& z) {
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  int count = 0;
  double highest = -std::numeric_limits<double>::infinity(), hu = 0.0, hv = 0.0;
  for (int i = -half; i <= half; ++i) {
    const auto r = static_cast<std::ptrdiff_t>(row) + i;
    if (r < 0 || r >= static_cast<std::ptrdiff_t>(m.yres)) continue;
    for (int j = -half; j <= half; ++j) {
      const auto c = static_cast<std::ptrdiff_t>(col) + j;
      if (c < 0 || c >= static_cast<std::ptrdiff_t>(m.xres)) continue;
      const double u = j, v = i;
      Eigen::Matrix<double, 6, 1> f;
      f << 1.0, u, v, u * u, u * v, v * v;
      a += f * f.transpose();
      const double zs = m.at(static_cast<std::size_t>(r), static_cast<std::size_t>(c));
      b += f * zs;
      if (zs > highest) {
        highest = zs;
        hu = u;
        hv = v;
      }
      ++count;
    }
  }
  if (count < 6) return false;
  const Eigen::Matrix<double, 6, 1> k = a.colPivHouseholderQr().solve(b);
  const double d = k[3], e = k[4], f = k[5];
  const double det = 4.0 * d * f - e * e;
  if (!(d < 0.0 && f < 0.0 && det > 0.0)) return false;
  // Gradient zero: [2d e; e 2f] [u v] = -[b c].
  du = (-k[1] * 2.0 * f + k[2] * e) / det;
  dv = (-k[2] * 2.0 * d + k[1] * e) / det;
  // Above the highest sample by at most half its drop to the mean of its 8
  // neighbours: a paraboloid's vertex, within 0.71 px of that sample, rises
  // at most a third of that drop above it; a peak that is no paraboloid (a
  // plateau, a step) would otherwise be overshot.
  z = k[0] + k[1] * du + k[2] * dv + d * du * du + e * du * dv + f * dv * dv;
  const auto hr = static_cast<std::ptrdiff_t>(row) + static_cast<std::ptrdiff_t>(hv);
  const auto hc = static_cast<std::ptrdiff_t>(col) + static_cast<std::ptrdiff_t>(hu);
  double around = 0.0;
  int n_around = 0;
  for (std::ptrdiff_t i = hr - 1; i <= hr + 1; ++i)
    for (std::ptrdiff_t j = hc - 1; j <= hc + 1; ++j) {
      if ((i == hr && j == hc) || i < 0 || j < 0 || i >= static_cast<std::ptrdiff_t>(m.yres) ||
          j >= static_cast<std::ptrdiff_t>(m.xres))
        continue;
      around += m.at(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
      ++n_around;
    }
  if (n_around > 0) z = std::min(z, highest + 0.5 * std::max(0.0, highest - around / n_around));
  return std::isfinite(du) && std::isfinite(dv) && std::isfinite(z);
}

}  // namespace

Apex fit_apex(const surface::HeightMap& m, std::size_t row, std::size_t col, int half) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    double du = 0.0, dv = 0.0, z = 0.0;
    if (!fit_once_apex(m, row, col, half, du, dv, z)) break;
    if (std::abs(du) <= 1.0 && std::abs(dv) <= 1.0)
      return {static_cast<double>(row) + dv, static_cast<double>(col) + du, z};
    if (attempt == 1 || std::abs(du) > 2.0 * half || std::abs(dv) > 2.0 * half) break;
    const double nr = std::round(static_cast<double>(row) + dv), nc = std::round(static_cast<double>(col) + du);
    if (nr < 0 || nc < 0 || nr >= static_cast<double>(m.yres) || nc >= static_cast<double>(m.xres)) break;
    row = static_cast<std::size_t>(nr);
    col = static_cast<std::size_t>(nc);
  }
  return {static_cast<double>(row), static_cast<double>(col), m.at(row, col)};
}

GrainMeasure measure_grain(const surface::HeightMap& m, const Grains& gs, std::size_t index, double level,
                           double fallback_base) {
  GrainMeasure out;
  const Grain& g = gs.grains[index];
  const auto gi = static_cast<std::int32_t>(index);
  const std::size_t peak_r = g.peak / m.xres, peak_c = g.peak % m.xres;
  const Apex apex = fit_apex(m, peak_r, peak_c, g.pixels >= 60 ? 2 : 1);

  // Chessboard distance to the grain within its box, by breadth-first search.
  const std::size_t margin = margin_px_apex(g.pixels), reach = margin + kRingWidthPx;
  const std::size_t r0 = g.row0 > reach ? g.row0 - reach : 0, r1 = std::min(g.row1 + reach, m.yres - 1);
  const std::size_t c0 = g.col0 > reach ? g.col0 - reach : 0, c1 = std::min(g.col1 + reach, m.xres - 1);
  const std::size_t bw = c1 - c0 + 1, bh = r1 - r0 + 1;
  constexpr std::uint16_t kFar = 0xFFFF;
  std::vector<std::uint16_t> dist(bw * bh, kFar);
  std::deque<std::size_t> queue;
  for (std::size_t r = g.row0; r <= g.row1; ++r)
    for (std::size_t c = g.col0; c <= g.col1; ++c)
      if (gs.label_at(r, c, m.xres) == gi) {
        dist[(r - r0) * bw + (c - c0)] = 0;
        queue.push_back((r - r0) * bw + (c - c0));
      }
  while (!queue.empty()) {
    const std::size_t b = queue.front();
    queue.pop_front();
    const std::uint16_t d = dist[b];
    if (d >= reach) continue;
    const std::size_t br = b / bw, bc = b % bw;
    for (std::size_t i = br > 0 ? br - 1 : 0; i <= std::min(br + 1, bh - 1); ++i)
      for (std::size_t j = bc > 0 ? bc - 1 : 0; j <= std::min(bc + 1, bw - 1); ++j)
        if (dist[i * bw + j] == kFar) {
          dist[i * bw + j] = static_cast<std::uint16_t>(d + 1);
          queue.push_back(i * bw + j);
        }
  }

  std::vector<double> ring;
  for (std::size_t i = 0; i < bh; ++i)
    for (std::size_t j = 0; j < bw; ++j) {
      const std::uint16_t d = dist[i * bw + j];
      if (d == kFar) continue;
      const std::size_t p = (i + r0) * m.xres + (j + c0);
      const std::int32_t l = gs.label_at(i + r0, j + c0, m.xres);
      if (d <= margin && (l < 0 || l == gi)) out.fill.push_back(static_cast<std::uint32_t>(p));
      if (d > margin && l < 0 && m.data[p] <= level) ring.push_back(m.data[p]);
    }
  const double base = ring.size() >= 8 ? median_apex(ring) : fallback_base;
  const double height = apex.z - base;
  if (!(height > 0.0) || !std::isfinite(height)) return out;

  // The half-height contour: where the samples cross base + height / 2,
  // between a grain pixel and its 4-neighbour, interpolated.
  const double half = base + 0.5 * height;
  const double dx = m.dx(), dy = m.dy();
  std::vector<double> reach_m;
  for (std::size_t r = g.row0; r <= g.row1; ++r)
    for (std::size_t c = g.col0; c <= g.col1; ++c) {
      const std::size_t p = r * m.xres + c;
      if (m.data[p] < half || gs.label_at(r, c, m.xres) != gi) continue;
      const double zp = m.data[p];
      const std::pair<int, int> steps[4] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
      for (const auto& [sr, sc] : steps) {
        if ((sr < 0 && r == 0) || (sr > 0 && r + 1 == m.yres) || (sc < 0 && c == 0) || (sc > 0 && c + 1 == m.xres))
          continue;
        const double zq = m.at(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(r) + sr),
                               static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + sc));
        if (!(zq < half)) continue;
        const double t = (zp - half) / (zp - zq);
        const double er = (static_cast<double>(r) + t * sr - apex.row) * dy;
        const double ec = (static_cast<double>(c) + t * sc - apex.col) * dx;
        reach_m.push_back(std::hypot(er, ec));
      }
    }
  double width = 2.0 * std::sqrt(static_cast<double>(g.pixels) * dx * dy / 3.14159265358979323846);
  if (!reach_m.empty()) {
    // The sphere through the apex and this contour (radius R + r for a
    // sphere imaged by a spherical tip, B.2): where it meets the substrate,
    // or, when its centre stands above the substrate (R < r), its equator
    // (the tip's shank then draws vertical walls: 2 (R + r)).
    const double rho = median_apex(reach_m);
    const double rc = (rho * rho + 0.25 * height * height) / height;
    width = rc <= height ? 2.0 * rc : 2.0 * std::sqrt(2.0 * rc * height - height * height);
  }

  const double row = std::clamp(apex.row, -0.5, static_cast<double>(m.yres) - 0.5);
  const double col = std::clamp(apex.col, -0.5, static_cast<double>(m.xres) - 0.5);
  DetectedParticle& q = out.particle;
  q.x = std::clamp((col + 0.5) * dx, 0.0, m.xreal);
  q.y = std::clamp((static_cast<double>(m.yres) - row - 0.5) * dy, 0.0, m.yreal);
  q.apex_z = apex.z;
  q.base_z = base;
  q.height = height;
  q.radius = 0.5 * height;
  q.width = width;
  q.pixels = g.pixels;
  out.ok = true;
  return out;
}

}  // namespace telenano::objects::detail
