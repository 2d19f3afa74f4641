// The steps of detect_particles (detect.hpp), private to the objects module:
// the grains (threshold and watershed), then each grain's apex, local
// substrate and width.
#pragma once

#include <algorithm>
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

// The grains and the pixels above the level (the mask), kept sparse: a
// scan's grains cover a few per cent of it, and a per-pixel array of a
// 4096^2 scan costs more to allocate than the whole search.
struct Grains {
  std::vector<Grain> grains;           // by peak pixel index
  std::vector<std::uint32_t> mask;     // pixel indices above the level, row-major
  std::vector<std::size_t> row_start;  // row r's entries: [row_start[r], row_start[r + 1])
  std::vector<std::int32_t> label;     // per mask entry: index in grains, -1 for none

  // The mask entry of pixel (r, c), -1 when it is not above the level.
  std::ptrdiff_t entry(std::size_t r, std::size_t c, std::size_t xres) const noexcept {
    const auto first = mask.begin() + static_cast<std::ptrdiff_t>(row_start[r]);
    const auto last = mask.begin() + static_cast<std::ptrdiff_t>(row_start[r + 1]);
    const auto p = static_cast<std::uint32_t>(r * xres + c);
    const auto it = std::lower_bound(first, last, p);
    return it != last && *it == p ? it - mask.begin() : -1;
  }
  // The grain of pixel (r, c), -1 for none.
  std::int32_t label_at(std::size_t r, std::size_t c, std::size_t xres) const noexcept {
    const std::ptrdiff_t e = entry(r, c, xres);
    return e < 0 ? -1 : label[static_cast<std::size_t>(e)];
  }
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
// pixel away, never more above the window's highest sample than half its
// drop to its 8 neighbours' mean (a plateau is not overshot); the pixel
// itself when the fit has no maximum there.
struct Apex {
  double row = 0.0, col = 0.0, z = 0.0;
};
Apex fit_apex(const surface::HeightMap& m, std::size_t row, std::size_t col, int half);

}  // namespace telenano::objects::detail
