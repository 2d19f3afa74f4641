// The closest point of a height map to a sphere that moves a little between
// calls (a probe sliding over a surface, one search per substep): Newton on
// the bicubic surface with its curvature, warm-started from the last call's
// point, the point straight below as a second candidate, and the bounded
// global search of closest_point.hpp as the fallback. Its cost does not grow
// with the map. docs/slave.md (Cost) gives the method and its figures.
#pragma once

#include "telenano/core/math.hpp"
#include "telenano/surface/closest_point.hpp"
#include "telenano/surface/height_map.hpp"
#include "telenano/surface/sampling.hpp"

namespace telenano::surface {

struct LocalSearchOptions {
  double near_field = 50e-9;  // clearance above which only the point below is sampled [m], > 0
  int iterations = 6;         // Newton samples of one round of the local search [-], >= 1
  ClosestPointOptions global{1e-6, Interpolation::kBicubic, 8, 20};  // the fallback's
};

// What one search leaves for the next (plain data, owned by the caller).
struct ClosestPointWarmStart {
  bool have_point = false;          // q_S holds a warm start; false: the next search starts cold
  Vec3 q_S = Vec3::Zero();          // the last closest point in S [m]
  Vec3 centre_S = Vec3::Zero();     // the sphere centre it was found for [m] (moves the start)
  SurfaceCurvatureSample q_sample;  // the map's sample at q_S (places the next start)
  bool q_sample_valid = false;      // q_sample belongs to q_S
};

struct LocalClosestPoint {
  Vec3 q_S = Vec3::Zero();       // closest surface point in S [m]
  Vec3 normal_S{0.0, 0.0, 1.0};  // outward (upward) unit surface normal at q [-]
  // +|centre - q| - R above the surface, -|centre - q| - R below [m]; beyond
  // near_field the vertical clearance above the point below, a bound from above.
  double separation = 0.0;
  int samples = 0;             // bicubic curvature samples taken (height-only reads and
                               // the global search's own not counted) [-]
  bool global_search = false;  // the global search ran
};

// The closest point to the sphere (centre_S [m], radius [m]); updates
// `start` for the next call. A cold start (start.have_point false) runs the
// global search. The map's z_unit must be its xy unit (m). Real-time safe:
// noexcept, no allocation, bounded work.
LocalClosestPoint local_closest_point_to_sphere(const HeightMap& map, const Vec3& centre_S, double radius,
                                                const LocalSearchOptions& options,
                                                ClosestPointWarmStart& start) noexcept;

}  // namespace telenano::surface
