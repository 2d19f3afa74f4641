// Sampling of a height map for the haptic loop: height, gradient and normal
// at any point of frame S (docs/notation-surface.md), bilinear or bicubic.
//
// The interpolated surface passes through the pixel centres. Outside the
// rectangle of pixel centres the coordinate is clamped to its edge: the map is
// extended flat (constant along the clamped axis), so the gradient component
// across that edge is 0 there. A NaN coordinate is treated as 0 (the near
// edge). Every function here is real-time safe: noexcept, no allocation, no
// lock, O(1) (about 10-20 ns a sample), and reads only inside the map. The
// map must be valid (HeightMap::validate) and not resized while sampled.
#pragma once

#include "telenano/core/math.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::surface {

enum class Interpolation {
  kBilinear,  // C0; gradient piecewise constant per cell. Cheapest.
  kBicubic,   // Catmull-Rom (Keys a = -1/2): C1, exact on quadratics; may overshoot by a few % at steps.
};

struct SurfaceSample {
  double z = 0.0;                // height [z_unit, m for topography]
  double dz_dx = 0.0;            // slope along x of S [z_unit / xy_unit]
  double dz_dy = 0.0;            // slope along y of S (upward in the image) [z_unit / xy_unit]
  Vec3 normal_S{0.0, 0.0, 1.0};  // unit outward (upward) normal (-dz/dx, -dz/dy, 1)/|.| in S [-]
};

// Height, gradient and normal at (x, y) of S [xy_unit]. Real-time safe.
SurfaceSample sample_bilinear(const HeightMap& map, double x, double y) noexcept;
SurfaceSample sample_bicubic(const HeightMap& map, double x, double y) noexcept;

// The bicubic sample with its second derivatives, for Newton searches on the
// surface (the closest point to a sphere near a curved edge, where the
// gradient alone converges slowly). The second derivatives are piecewise
// linear (the surface is C1: they jump across cell boundaries) and 0 across
// a clamped edge, like the gradient. About 1.4 times the cost of
// sample_bicubic. Real-time safe.
struct SurfaceCurvatureSample {
  SurfaceSample first;    // bit for bit what sample_bicubic gives
  double d2z_dx2 = 0.0;   // [z_unit / xy_unit^2]
  double d2z_dxdy = 0.0;  // [z_unit / xy_unit^2]
  double d2z_dy2 = 0.0;   // [z_unit / xy_unit^2]
};
SurfaceCurvatureSample sample_bicubic_curvature(const HeightMap& map, double x, double y) noexcept;
SurfaceSample sample(const HeightMap& map, double x, double y, Interpolation how) noexcept;

// Height only [z_unit], cheaper than sample_bilinear / sample_bicubic; the
// bicubic one is bit for bit sample_bicubic(...).z. Real-time safe.
double height_bilinear(const HeightMap& map, double x, double y) noexcept;
double height_bicubic(const HeightMap& map, double x, double y) noexcept;

}  // namespace telenano::surface
