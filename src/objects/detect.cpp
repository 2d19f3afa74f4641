// detect_particles (detect.hpp): levelling, threshold, grains, and each
// grain measured (its apex, local substrate and width), on two threads.
#include "telenano/objects/detect.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "detect_steps.hpp"
#include "telenano/core/error.hpp"

namespace telenano::objects {

Detection detect_particles(surface::HeightMap map, const DetectOptions& o, std::string_view where) {
  if (map.z_unit != "m")
    throw InvalidParameter(where, map.z_unit,
                           fmt::format("channel {} ('{}') has z in '{}': detection needs heights in metres (m)", map.id,
                                       map.title, map.z_unit));
  if (!(std::isfinite(o.min_height) && o.min_height >= 0.0))
    throw InvalidParameter("--min-height", o.min_height, "must be finite and > 0 [m]");
  if (!(std::isfinite(o.min_height_floor) && o.min_height_floor >= 0.0))
    throw InvalidParameter("min_height_floor", o.min_height_floor, "must be finite and >= 0 [m]");
  map.validate(where);

  Detection out;
  level_for_detection(map, o.levelling);
  const RobustLevel level = robust_level(map);
  out.median = level.median;
  out.noise_sigma = level.sigma;
  const double top = map.z_range().second - level.median;
  out.min_height = o.min_height > 0.0 ? o.min_height
                                      : std::max({kAutoMinHeightSigmas * level.sigma, 0.01 * top, o.min_height_floor});
  if (!(out.min_height > 0.0)) {  // a constant scan: nothing stands out
    out.levelled = std::move(map);
    return out;
  }
  // At least a hundredth of the min height: a scan without noise (float
  // rounding for a sigma) would otherwise put half its substrate in grains.
  out.mask_level = level.median + std::clamp(kMaskSigmas * level.sigma, 0.01 * out.min_height, 0.5 * out.min_height);
  const double dynamic = std::max(kSplitSigmas * level.sigma, 1e-3 * out.min_height);
  const detail::Grains grains = detail::find_grains(map, out.mask_level, dynamic);
  out.grains = grains.grains.size();

  // Each grain on its own: split in two contiguous halves, one per thread,
  // so the result does not depend on the threads.
  std::vector<detail::GrainMeasure> measures(grains.grains.size());
  const auto measure_range = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      measures[i] = detail::measure_grain(map, grains, i, out.mask_level, level.median);
  };
  const std::size_t n = measures.size();
  if (n >= 64) {
    std::thread other(measure_range, n / 2, n);
    measure_range(0, n / 2);
    other.join();
  } else {
    measure_range(0, n);
  }

  std::vector<std::pair<std::uint32_t, float>> fill;
  for (detail::GrainMeasure& g : measures) {
    if (!g.ok || g.particle.height < out.min_height) continue;
    out.particles.push_back(g.particle);
    for (std::uint32_t p : g.fill) fill.emplace_back(p, static_cast<float>(g.particle.base_z));
  }
  // A pixel within the margins of two grains starts from the first's base.
  std::stable_sort(fill.begin(), fill.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  fill.erase(std::unique(fill.begin(), fill.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
             fill.end());
  out.fill_pixels.reserve(fill.size());
  out.fill_start.reserve(fill.size());
  for (const auto& [p, z] : fill) {
    out.fill_pixels.push_back(p);
    out.fill_start.push_back(z);
  }
  out.levelled = std::move(map);
  return out;
}

}  // namespace telenano::objects
