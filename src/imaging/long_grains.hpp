// The long grains of a rescan image, where the picture looks for its rods
// (picture.hpp): the connected regions above the detection's mask level
// (8-neighbours), not the watershed's grains, which cut a ridge that runs
// across the pixel grid wherever its sampled crest dips. A rod lying flat,
// dilated by the tip, images as a stadium: its length along the region's
// principal axis less its breadth across it is the rod's axis length, at
// any level (docs/imaging.md, "Local rescans").
#pragma once

#include <vector>

#include "telenano/core/math.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::imaging::detail {

struct LongGrain {
  Vec3 mid = Vec3::Zero();   // centroid in the image's frame, z 0 [m]
  Vec3 dir = Vec3::UnitX();  // principal axis, unit, z 0
  double axis = 0.0;         // length - breadth [m]
};

// The regions of `image` above `level` that stand `min_height` above `base`
// at their highest (as the detection's particles must) and whose axis
// (length - breadth) is at least `min_axis` [m] and half their breadth.
std::vector<LongGrain> long_grains(const surface::HeightMap& image, double level, double base, double min_height,
                                   double min_axis);

}  // namespace telenano::imaging::detail
