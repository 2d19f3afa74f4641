// The levelling choice of the detection and the substrate's robust level
// and noise (detect.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "telenano/core/error.hpp"
#include "telenano/objects/detect.hpp"
#include "telenano/surface/processing.hpp"

namespace telenano::objects {
namespace {

// Median of `v` (reordered) [m]; 0 for an empty vector.
double median_in_place_lv(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Least-squares plane z = a + bx u + by v through the samples at most
// `ceiling`, in pixel coordinates u = column, v = row; subtracted from every
// sample.
void level_plane_below(surface::HeightMap& m, double ceiling) {
  double n = 0, su = 0, sv = 0, sz = 0, suu = 0, svv = 0, suv = 0, suz = 0, svz = 0;
  for (std::size_t r = 0; r < m.yres; ++r) {
    const double v = static_cast<double>(r);
    double rn = 0, ru = 0, rz = 0, ruu = 0, ruz = 0;
    const surface::Sample* row = m.data.data() + r * m.xres;
    for (std::size_t c = 0; c < m.xres; ++c) {
      const double z = row[c];
      if (!(z <= ceiling)) continue;
      const double u = static_cast<double>(c);
      rn += 1;
      ru += u;
      rz += z;
      ruu += u * u;
      ruz += u * z;
    }
    n += rn;
    su += ru;
    sz += rz;
    suu += ruu;
    suz += ruz;
    sv += rn * v;
    svv += rn * v * v;
    suv += ru * v;
    svz += rz * v;
  }
  if (n < 3) return;
  // Normal equations around the means.
  const double mu = su / n, mv = sv / n, mz = sz / n;
  const double cuu = suu / n - mu * mu, cvv = svv / n - mv * mv, cuv = suv / n - mu * mv;
  const double cuz = suz / n - mu * mz, cvz = svz / n - mv * mz;
  const double det = cuu * cvv - cuv * cuv;
  if (!(std::abs(det) > 1e-12 * std::max(1.0, cuu * cvv))) return;
  const double bu = (cuz * cvv - cvz * cuv) / det;
  const double bv = (cvz * cuu - cuz * cuv) / det;
  const double a = mz - bu * mu - bv * mv;
  for (std::size_t r = 0; r < m.yres; ++r) {
    const double base = a + bv * static_cast<double>(r);
    surface::Sample* row = m.data.data() + r * m.xres;
    for (std::size_t c = 0; c < m.xres; ++c)
      row[c] = static_cast<surface::Sample>(row[c] - (base + bu * static_cast<double>(c)));
  }
}

// Subtracts from every row the median of its samples at most `ceiling`
// (the row's median when none is).
void level_rows_below(surface::HeightMap& m, double ceiling) {
  std::vector<double> row_values;
  row_values.reserve(m.xres);
  for (std::size_t r = 0; r < m.yres; ++r) {
    surface::Sample* row = m.data.data() + r * m.xres;
    row_values.clear();
    for (std::size_t c = 0; c < m.xres; ++c)
      if (row[c] <= ceiling) row_values.push_back(row[c]);
    if (row_values.empty()) row_values.assign(row, row + m.xres);
    const double med = median_in_place_lv(row_values);
    for (std::size_t c = 0; c < m.xres; ++c) row[c] = static_cast<surface::Sample>(row[c] - med);
  }
}

}  // namespace

DetectLevelling detect_levelling_by_name(std::string_view name) {
  if (name == "plane") return DetectLevelling::kPlane;
  if (name == "lines") return DetectLevelling::kLines;
  if (name == "none") return DetectLevelling::kNone;
  throw InvalidParameter("--level", name, "must be plane, lines or none");
}

std::string_view detect_levelling_name(DetectLevelling how) noexcept {
  switch (how) {
    case DetectLevelling::kLines: return "lines";
    case DetectLevelling::kNone: return "none";
    case DetectLevelling::kPlane: break;
  }
  return "plane";
}

RobustLevel robust_level(const surface::HeightMap& m) {
  if (m.data.empty()) return {};
  // Every k-th row and column: at most about 2^20 samples.
  std::size_t k = 1;
  while ((m.xres / k) * (m.yres / k) > (std::size_t{1} << 20)) ++k;
  std::vector<double> v;
  v.reserve((m.xres / k + 1) * (m.yres / k + 1));
  for (std::size_t r = k / 2; r < m.yres; r += k)
    for (std::size_t c = k / 2; c < m.xres; c += k) v.push_back(m.at(r, c));
  RobustLevel out;
  out.median = median_in_place_lv(v);
  for (double& z : v) z = std::abs(z - out.median);
  out.sigma = 1.4826 * median_in_place_lv(v);
  return out;
}

void level_for_detection(surface::HeightMap& m, DetectLevelling how) {
  if (how == DetectLevelling::kNone) return;
  if (how == DetectLevelling::kPlane) {
    surface::level_plane(m);
  } else {
    surface::flatten_lines(m, surface::LineMethod::kMedian);
  }
  const RobustLevel first = robust_level(m);
  const double ceiling = first.median + kMaskSigmas * first.sigma;
  if (how == DetectLevelling::kPlane) {
    level_plane_below(m, ceiling);
  } else {
    level_rows_below(m, ceiling);
  }
}

}  // namespace telenano::objects
