#include "telenano/surface/processing.hpp"

#include <algorithm>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "telenano/core/error.hpp"

namespace telenano::surface {
namespace {

// A zero map of xres x yres over xreal x yreal [xy_unit] with m's id, title,
// offsets, units and metadata: m's samples are not copied.
HeightMap same_header(const HeightMap& m, std::size_t xres, std::size_t yres, double xreal, double yreal) {
  HeightMap out = make_height_map(xres, yres, xreal, yreal);
  std::tie(out.id, out.title, out.xoff, out.yoff, out.xy_unit, out.z_unit, out.metadata) =
      std::tie(m.id, m.title, m.xoff, m.yoff, m.xy_unit, m.z_unit, m.metadata);
  return out;
}

}  // namespace

Plane fit_plane(const HeightMap& m) {
  m.validate("height map");
  // On a regular grid x and y are uncorrelated, so the normal equations
  // decouple around the centre of the grid.
  const double nx = static_cast<double>(m.xres), ny = static_cast<double>(m.yres);
  const double xc = 0.5 * m.xreal, yc = 0.5 * m.yreal;
  double sum = 0.0, sxz = 0.0, syz = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t c = 0; c < m.xres; ++c) {
    const double u = m.x_of_col(c) - xc;
    sxx += u * u;
  }
  sxx *= ny;
  for (std::size_t r = 0; r < m.yres; ++r) {
    const double v = m.y_of_row(r) - yc;
    syy += v * v * nx;
    double row_sum = 0.0, row_xz = 0.0;
    for (std::size_t c = 0; c < m.xres; ++c) {
      const double z = m.at(r, c);
      row_sum += z;
      row_xz += (m.x_of_col(c) - xc) * z;
    }
    sum += row_sum;
    sxz += row_xz;
    syz += v * row_sum;
  }
  Plane p;
  p.bx = sxx > 0.0 ? sxz / sxx : 0.0;
  p.by = syy > 0.0 ? syz / syy : 0.0;
  p.a = sum / (nx * ny) - p.bx * xc - p.by * yc;
  return p;
}

Plane level_plane(HeightMap& m) {
  const Plane p = fit_plane(m);
  for (std::size_t r = 0; r < m.yres; ++r) {
    const double base = p.a + p.by * m.y_of_row(r);
    for (std::size_t c = 0; c < m.xres; ++c) m.set(r, c, m.at(r, c) - (base + p.bx * m.x_of_col(c)));
  }
  return p;
}

void flatten_lines(HeightMap& m, LineMethod method) {
  m.validate("height map");
  std::vector<double> row(m.xres);
  for (std::size_t r = 0; r < m.yres; ++r) {
    Sample* z = m.data.data() + r * m.xres;
    double offset = 0.0;
    if (method == LineMethod::kMean) {
      for (std::size_t c = 0; c < m.xres; ++c) offset += z[c];
      offset /= static_cast<double>(m.xres);
    } else {
      std::copy(z, z + m.xres, row.begin());
      const auto mid = row.begin() + static_cast<std::ptrdiff_t>(m.xres / 2);
      std::nth_element(row.begin(), mid, row.end());
      offset = *mid;
      if (m.xres % 2 == 0) offset = 0.5 * (offset + *std::max_element(row.begin(), mid));
    }
    for (std::size_t c = 0; c < m.xres; ++c) z[c] = static_cast<Sample>(z[c] - offset);
  }
}

HeightMap crop(const HeightMap& m, std::size_t col, std::size_t row, std::size_t width, std::size_t height) {
  m.validate("height map");
  if (width == 0 || col >= m.xres || width > m.xres - col) {
    throw InvalidParameter("crop width", static_cast<double>(width),
                           fmt::format("columns [{}, {}+width) must lie in [0, {})", col, col, m.xres));
  }
  if (height == 0 || row >= m.yres || height > m.yres - row) {
    throw InvalidParameter("crop height", static_cast<double>(height),
                           fmt::format("rows [{}, {}+height) must lie in [0, {})", row, row, m.yres));
  }
  HeightMap out =
      same_header(m, width, height, m.dx() * static_cast<double>(width), m.dy() * static_cast<double>(height));
  out.xoff = m.xoff + m.dx() * static_cast<double>(col);
  out.yoff = m.yoff + m.dy() * static_cast<double>(row);
  for (std::size_t r = 0; r < height; ++r) {
    std::copy_n(m.data.begin() + static_cast<std::ptrdiff_t>((row + r) * m.xres + col), width,
                out.data.begin() + static_cast<std::ptrdiff_t>(r * width));
  }
  return out;
}

HeightMap resample(const HeightMap& m, std::size_t xres, std::size_t yres, Interpolation how) {
  m.validate("height map");
  HeightMap out = same_header(m, xres, yres, m.xreal, m.yreal);
  for (std::size_t r = 0; r < yres; ++r) {
    const double y = out.y_of_row(r);
    for (std::size_t c = 0; c < xres; ++c) out.set(r, c, sample(m, out.x_of_col(c), y, how).z);
  }
  return out;
}

}  // namespace telenano::surface
