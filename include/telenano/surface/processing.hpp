// Basic processing of height maps, as Gwyddion's Level and Basic operations
// do it. All setup-time (allocate, may throw InvalidParameter); none is
// real-time safe.
#pragma once

#include <cstddef>

#include "telenano/surface/height_map.hpp"
#include "telenano/surface/sampling.hpp"

namespace telenano::surface {

// z = a + bx x + by y, x and y in S [xy_unit].
struct Plane {
  double a = 0.0;   // [z_unit]
  double bx = 0.0;  // [z_unit / xy_unit]
  double by = 0.0;  // [z_unit / xy_unit]
};

// Least-squares plane through all samples (Gwyddion's "plane level").
Plane fit_plane(const HeightMap& map);
// Subtracts the fitted plane; the result has zero mean and no tilt. Returns it.
Plane level_plane(HeightMap& map);

enum class LineMethod { kMean, kMedian };
// Line flattening (Gwyddion's "align rows"): subtracts from every row its
// mean or median, removing the scan-line offsets of slow-axis drift.
void flatten_lines(HeightMap& map, LineMethod method = LineMethod::kMedian);

// The sub-map of `width` x `height` pixels whose top-left pixel is (row, col)
// (rows counted from the top). Real sizes shrink accordingly; the offsets
// move to the new corner (xoff += col dx, yoff += row dy, Gwyddion's
// convention). Throws InvalidParameter when the rectangle leaves the map.
HeightMap crop(const HeightMap& map, std::size_t col, std::size_t row, std::size_t width, std::size_t height);

// The map on a new grid of xres x yres pixels over the same area, sampled at
// the new pixel centres by `how`. Throws InvalidParameter for a zero or
// absurd size.
HeightMap resample(const HeightMap& map, std::size_t xres, std::size_t yres,
                   Interpolation how = Interpolation::kBicubic);

}  // namespace telenano::surface
