// The steps of detect_particles (detect.hpp), private to the objects module:
// the grains (threshold and watershed), then each grain's apex, local
// substrate and width.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "telenano/objects/detect.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::objects::detail {

// One grain of the watershed.
struct Grain {
  std::uint32_t peak = 0;                              // pixel index of its highest (smoothed) sample
  std::size_t pixels = 0;                              // area [px]
  std::size_t row0 = 0, row1 = 0, col0 = 0, col1 = 0;  // bounding box, inclusive
};

struct Grains {
  std::vector<Grain> grains;        // by peak pixel index
  std::vector<std::int32_t> label;  // per pixel: index in grains, -1 outside every grain
};

// The grains of `m`: the connected pixels above `level` (8-neighbours),
// flooded from the top down on the 3 x 3 binomial mean; two regions that meet stay
// apart when the lower one's peak stands more than `dynamic` above the
// meeting point, else the lower one joins the higher. Grains smaller than
// kMinGrainPixels are dropped (their label is -1).
Grains find_grains(const surface::HeightMap& m, double level, double dynamic);

// What measure_grain finds; ok is false when the grain has no apex inside the scan.
struct GrainMeasure {
  bool ok = false;
  DetectedParticle particle;
  std::vector<std::uint32_t> fill;  // the grain dilated by its margin, less other grains' pixels
};

// The apex (quadratic fit around the peak), the local substrate (median of
// the ring of samples just outside the grain's margin, not above `level`;
// `fallback_base` when the ring is too small) and the apparent width (the
// base of the spherical cap through the apex and the half-height contour).
GrainMeasure measure_grain(const surface::HeightMap& m, const Grains& g, std::size_t index, double level,
                           double fallback_base);

// The fitted apex around pixel (row, col): sub-pixel row, column and
// height. Least-squares quadratic over the (2 half + 1)^2 neighbourhood
// (clipped to the map), recentred once when the vertex falls more than a
// pixel away, never above the highest sample of the window; the pixel
// itself when the fit has no maximum there.
struct Apex {
  double row = 0.0, col = 0.0, z = 0.0;
};
Apex fit_apex(const surface::HeightMap& m, std::size_t row, std::size_t col, int half);

}  // namespace telenano::objects::detail
