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

// A plane z = a + bu u + bv v in pixel coordinates (u column, v row).
struct PixelPlaneLv {
  double a = 0.0, bu = 0.0, bv = 0.0;
  double at(double u, double v) const noexcept { return a + bu * u + bv * v; }
};

// A regular subsample of at most about `samples`: every k-th row and column
// from k / 2.
std::size_t subsample_step_lv(const surface::HeightMap& m, std::size_t samples) {
  std::size_t k = 1;
  while ((m.xres / k) * (m.yres / k) > samples) ++k;
  return k;
}

// The plane of the samples of the subsample, less `removed`, that are no
// higher than median + kMaskSigmas sigma (least squares), and that sigma;
// false when too few.
// `z` and `sorted` are scratch space, kept from one pass to the next (fresh
// pages cost more than the fit).
bool fit_plane_below(const surface::HeightMap& m, std::size_t k, const PixelPlaneLv& removed, PixelPlaneLv& out,
                     double& sigma, std::vector<double>& z, std::vector<double>& sorted) {
  z.clear();
  for (std::size_t r = k / 2; r < m.yres; r += k)
    for (std::size_t c = k / 2; c < m.xres; c += k)
      z.push_back(m.at(r, c) - removed.at(static_cast<double>(c), static_cast<double>(r)));
  sorted.assign(z.begin(), z.end());
  const double median = median_in_place_lv(sorted);
  for (double& v : sorted) v = std::abs(v - median);
  sigma = 1.4826 * median_in_place_lv(sorted);
  const double ceiling = median + kMaskSigmas * sigma;
  double n = 0, su = 0, sv = 0, sz = 0, suu = 0, svv = 0, suv = 0, suz = 0, svz = 0;
  std::size_t i = 0;
  for (std::size_t r = k / 2; r < m.yres; r += k)
    for (std::size_t c = k / 2; c < m.xres; c += k, ++i) {
      if (!(z[i] <= ceiling)) continue;
      const double u = static_cast<double>(c), v = static_cast<double>(r);
      n += 1;
      su += u;
      sv += v;
      sz += z[i];
      suu += u * u;
      svv += v * v;
      suv += u * v;
      suz += u * z[i];
      svz += v * z[i];
    }
  if (n < 3) return false;
  // Normal equations around the means.
  const double mu = su / n, mv = sv / n, mz = sz / n;
  const double cuu = suu / n - mu * mu, cvv = svv / n - mv * mv, cuv = suv / n - mu * mv;
  const double cuz = suz / n - mu * mz, cvz = svz / n - mv * mz;
  const double det = cuu * cvv - cuv * cuv;
  if (!(std::abs(det) > 1e-12 * std::max(1.0, cuu * cvv))) return false;
  out.bu = (cuz * cvv - cvz * cuv) / det;
  out.bv = (cvz * cuu - cuz * cuv) / det;
  out.a = mz - out.bu * mu - out.bv * mv;
  return true;
}

// The plane of the substrate without the particles, fitted again on a
// subsample of about 2^18 samples (its plane is known to about sigma / 500)
// until it moves by less than a hundredth of the noise across the scan (at
// most 6 passes), then subtracted from every sample. Each pass
// drops the samples above median + kMaskSigmas sigma of the previous one,
// so that a tilt left by the particles does not cut off one side of the
// substrate.
void level_plane_below(surface::HeightMap& m) {
  const std::size_t k = subsample_step_lv(m, std::size_t{1} << 18);
  PixelPlaneLv total;
  std::vector<double> z, sorted;
  for (int pass = 0; pass < 6; ++pass) {
    PixelPlaneLv step;
    double sigma = 0.0;
    if (!fit_plane_below(m, k, total, step, sigma, z, sorted)) break;
    total.a += step.a;
    total.bu += step.bu;
    total.bv += step.bv;
    const double span =
        std::abs(step.bu) * static_cast<double>(m.xres) + std::abs(step.bv) * static_cast<double>(m.yres);
    if (span <= 1e-2 * sigma) break;
  }
  for (std::size_t r = 0; r < m.yres; ++r) {
    const double base = total.a + total.bv * static_cast<double>(r);
    surface::Sample* row = m.data.data() + r * m.xres;
    for (std::size_t c = 0; c < m.xres; ++c)
      row[c] = static_cast<surface::Sample>(row[c] - (base + total.bu * static_cast<double>(c)));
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
  const std::size_t k = subsample_step_lv(m, std::size_t{1} << 20);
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
  if (how == DetectLevelling::kPlane) {
    level_plane_below(m);
  } else {
    const RobustLevel first = robust_level(m);
    level_rows_below(m, first.median + kMaskSigmas * first.sigma);
  }
}

}  // namespace telenano::objects
