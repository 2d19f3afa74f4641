#include "long_grains.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "telenano/core/pair_moments.hpp"

namespace telenano::imaging::detail {

std::vector<LongGrain> long_grains(const surface::HeightMap& image, double level, double base, double min_height,
                                   double min_axis) {
  const std::size_t nx = image.xres, ny = image.yres, n = nx * ny;
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<std::size_t> region, stack;
  std::vector<LongGrain> out;
  for (std::size_t start = 0; start < n; ++start) {
    if (seen[start] != 0 || !(image.data[start] > level)) continue;
    // The region: a flood fill over 8-neighbours above the level.
    region.clear();
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const std::size_t p = stack.back();
      stack.pop_back();
      region.push_back(p);
      const std::size_t r = p / nx, c = p % nx;
      for (std::size_t i = r > 0 ? r - 1 : 0; i <= std::min(r + 1, ny - 1); ++i)
        for (std::size_t j = c > 0 ? c - 1 : 0; j <= std::min(c + 1, nx - 1); ++j) {
          const std::size_t q = i * nx + j;
          if (seen[q] == 0 && image.data[q] > level) {
            seen[q] = 1;
            stack.push_back(q);
          }
        }
    }
    if (region.size() < 3) continue;
    double top = level;
    for (std::size_t p : region) top = std::max(top, static_cast<double>(image.data[p]));
    if (top - base < min_height) continue;  // a residue of the z loop, not an object
    // Its centroid and principal axis (second moments of the pixel centres).
    PairMoments mo;
    for (std::size_t p : region) mo.add(image.x_of_col(p % nx), image.y_of_row(p / nx));
    const double cx = mo.mean_x(), cy = mo.mean_y();
    const double angle = 0.5 * std::atan2(2.0 * mo.cov(), mo.var_x() - mo.var_y());
    const double ux = std::cos(angle), uy = std::sin(angle);
    // Its extents along and across the axis, and a pixel's own extent each way.
    double a0 = 0.0, a1 = 0.0, b0 = 0.0, b1 = 0.0;
    for (std::size_t p : region) {
      const double ex = image.x_of_col(p % nx) - cx, ey = image.y_of_row(p / nx) - cy;
      const double along = ex * ux + ey * uy, across = ey * ux - ex * uy;
      a0 = std::min(a0, along);
      a1 = std::max(a1, along);
      b0 = std::min(b0, across);
      b1 = std::max(b1, across);
    }
    const double dx = image.dx(), dy = image.dy();
    const double length = a1 - a0 + dx * std::abs(ux) + dy * std::abs(uy);
    const double breadth = b1 - b0 + dx * std::abs(uy) + dy * std::abs(ux);
    const double axis = length - breadth;
    if (axis < std::max(min_axis, 0.5 * breadth)) continue;
    out.push_back({Vec3(cx, cy, 0.0), Vec3(ux, uy, 0.0), axis});
  }
  return out;
}

}  // namespace telenano::imaging::detail
