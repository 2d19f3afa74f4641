// fill_substrate (detect.hpp): the pixels the particles cover, solved from
// the substrate around them (a harmonic fill by successive over-relaxation).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "telenano/objects/detect.hpp"

namespace telenano::objects {
namespace {

constexpr double kFillRelaxation = 1.85;  // SOR factor, in (1, 2)
constexpr int kFillMaxSweeps = 3000;

}  // namespace

surface::HeightMap fill_substrate(const Detection& d) {
  surface::HeightMap m = d.levelled;
  if (d.fill_pixels.empty()) return m;
  const std::size_t n = m.xres * m.yres;
  std::vector<std::uint8_t> hole(n, 0);
  std::vector<double> z(d.fill_pixels.size());
  for (std::size_t i = 0; i < d.fill_pixels.size(); ++i) {
    hole[d.fill_pixels[i]] = 1;
    z[i] = d.fill_start[i];
  }
  // Where each hole pixel's 4-neighbours are: another hole pixel (its index
  // in z), a fixed sample, or off the map (left out: a free edge).
  struct Neighbours {
    std::int64_t at[4];  // >= 0: index in z; -1: fixed sample (value in fixed); -2: off the map
    double fixed[4];
  };
  std::vector<Neighbours> nb(d.fill_pixels.size());
  for (std::size_t i = 0; i < d.fill_pixels.size(); ++i) {
    const std::size_t p = d.fill_pixels[i], r = p / m.xres, c = p % m.xres;
    const bool inside[4] = {r > 0, r + 1 < m.yres, c > 0, c + 1 < m.xres};
    const std::size_t q[4] = {p - m.xres, p + m.xres, p - 1, p + 1};
    for (int k = 0; k < 4; ++k) {
      nb[i].fixed[k] = 0.0;
      if (!inside[k]) {
        nb[i].at[k] = -2;
      } else if (hole[q[k]]) {
        const auto it = std::lower_bound(d.fill_pixels.begin(), d.fill_pixels.end(), static_cast<std::uint32_t>(q[k]));
        nb[i].at[k] = it - d.fill_pixels.begin();
      } else {
        nb[i].at[k] = -1;
        nb[i].fixed[k] = m.data[q[k]];
      }
    }
  }
  // Sweeps until the largest change is below a thousandth of the noise (or
  // of the height range without noise).
  const auto [zmin, zmax] = m.z_range();
  const double tol = 1e-3 * (d.noise_sigma > 0.0 ? d.noise_sigma : 1e-3 * (zmax - zmin));
  for (int sweep = 0; sweep < kFillMaxSweeps; ++sweep) {
    double change = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i) {
      double sum = 0.0;
      int count = 0;
      for (int k = 0; k < 4; ++k) {
        const std::int64_t a = nb[i].at[k];
        if (a == -2) continue;
        sum += a >= 0 ? z[static_cast<std::size_t>(a)] : nb[i].fixed[k];
        ++count;
      }
      if (count == 0) continue;
      const double delta = kFillRelaxation * (sum / count - z[i]);
      z[i] += delta;
      change = std::max(change, std::abs(delta));
    }
    if (change <= tol) break;
  }
  for (std::size_t i = 0; i < z.size(); ++i) m.data[d.fill_pixels[i]] = static_cast<surface::Sample>(z[i]);
  return m;
}

}  // namespace telenano::objects
