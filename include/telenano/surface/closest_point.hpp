// The point of the surface closest to the tip sphere, for contact forces.
//
// Given the sphere's centre p_S (frame S) and radius R, find the surface
// point q_S = (x, y, z(x, y)) that minimises |p_S - q_S|. Method:
//  1. d0 = |p_z - z(p_x, p_y)| bounds the answer: a point farther than d0
//     sideways is farther than the point straight below, so the search
//     square is p +- min(d0, max_search_radius) in x and y;
//  2. a scan of the pixel centres in that square (at most max_scan per side,
//     coarser strides on big squares) picks the start;
//  3. Gauss-Newton on |p - q(x, y)|^2 with backtracking refines it on the
//     interpolated surface until the step is below 1e-6 pixel.
// Accuracy: converged points are local minima to ~1e-6 px laterally; the
// scan makes the result global within the square when its stride is one
// pixel (square <= max_scan px wide) up to features narrower than a pixel.
// Limits: when d0 > max_search_radius a closer point beyond the radius is
// missed (contact is then far away anyway); on the bilinear surface the
// minimum may sit on a cell edge where the gradient jumps (converged may be
// false after max_iterations, q is still the best point found).
// Real-time safe: noexcept, no allocation, bounded work (max_scan^2 grid
// reads + max_iterations samples).
#pragma once

#include <cstddef>

#include "telenano/core/math.hpp"
#include "telenano/surface/height_map.hpp"
#include "telenano/surface/sampling.hpp"

namespace telenano::surface {

struct ClosestPointOptions {
  double max_search_radius = 1e-6;                        // bound on the lateral search [xy_unit]
  Interpolation interpolation = Interpolation::kBicubic;  // surface to refine on
  int max_scan = 32;                                      // scan samples per side of the square [-]
  int max_iterations = 20;                                // Gauss-Newton iterations [-]
};

struct ClosestPoint {
  Vec3 q_S{0.0, 0.0, 0.0};       // closest surface point in S [m]
  Vec3 normal_S{0.0, 0.0, 1.0};  // outward (upward) unit surface normal at q [-]
  double distance = 0.0;         // |p - q|, >= 0 [m]
  double separation = 0.0;       // signed gap: +distance - R above the surface, -distance - R below [m]
  bool converged = false;        // the refinement met its tolerance
};

// See the file comment. p_S in S [m], radius >= 0 [m]; the map's z_unit
// must be the xy unit (m) for distances to mean anything. Real-time safe.
ClosestPoint closest_point_to_sphere(const HeightMap& map, const Vec3& p_S, double radius,
                                     const ClosestPointOptions& options = {}) noexcept;

}  // namespace telenano::surface
