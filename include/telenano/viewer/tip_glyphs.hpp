// Geometry of the tip's glyphs in frame G (display_frame.hpp): the ball, the
// force cone and the dotted lines. Their sizes are fractions of the scan's
// longer side (G units), not physical: a 30 nm tip on a 10 um scan would be
// invisible at scale. Pure functions: noexcept, no allocation.
#pragma once

#include <array>

#include "telenano/core/math.hpp"
#include "telenano/viewer/display_frame.hpp"
#include "telenano/viewer/scene.hpp"

namespace telenano::viewer {

inline constexpr double kBallRadius = 0.02;     // [G units]
inline constexpr double kConeMaxLength = 0.24;  // at full_scale [G units]
inline constexpr double kConeMinLength = 0.03;  // the log scale's length at its floor [G units]
inline constexpr double kConeBaseRatio = 0.25;  // base radius / length [-]
inline constexpr double kConeGap =
    0.6 * kBallRadius;  // between the ball and the cone: the ball stays visible [G units]

// Centre of the ball for a tip apex at p_ST: resting on the apex, so that it
// touches the drawn surface when the tip touches the sample, whatever the
// vertical exaggeration [G units].
inline Vec3 ball_centre_G(const DisplayFrame& frame, const Vec3& p_ST) noexcept {
  return frame.to_G(p_ST) + Vec3(0.0, 0.0, kBallRadius);
}

// Length of the force cone for a force of `magnitude` [N]; 0 below the floor
// or for a non-finite value (no cone) [G units].
double cone_length(const ForceGlyph& glyph, double magnitude) noexcept;

struct Cone {
  bool visible = false;
  Vec3 apex_G{0.0, 0.0, 0.0};  // [G units]
  Vec3 base_G{0.0, 0.0, 0.0};  // centre of the base disc [G units]
  double base_radius = 0.0;    // [G units]
};

// The cone for the force f_T_S on the ball centred at ball_G: its axis runs
// along the force through the ball's centre and it points along the force
// (from base to apex). It sits on the ball's upper side, kConeGap off its
// surface, so it is never buried in the sample: for a force with z >= 0
// (repulsive, or lateral) the base faces the ball and the apex points away;
// for z < 0 (attractive) the apex is over the top of the ball and points
// down at it.
Cone force_cone(const Vec3& ball_G, const Vec3& f_T_S, const ForceGlyph& glyph) noexcept;

enum class LineKind {
  kToSurface,  // from the ball straight down (or up) to the surface
  kToAxis,     // towards the axes, parallel to them, reading off x, y and z
};

struct Segment {
  Vec3 a_G{0.0, 0.0, 0.0};
  Vec3 b_G{0.0, 0.0, 0.0};
  LineKind kind = LineKind::kToAxis;
};

struct TipLines {
  std::array<Segment, 6> segments{};
  int count = 0;
};

// The dotted lines of a ball at ball_G over the surface height surface_z_G
// (both G units). The axes run along the scan's front edge (y_S = 0, the x
// axis), left edge (x_S = 0, the y axis) and up from their corner (the z
// axis), at the floor height floor_z_G. Lines: ball to the surface; ball to
// the x-z plane of the x axis, then down to the x axis (x) and across to the
// z axis (z); ball to the y-z plane of the y axis, then down to the y axis (y).
TipLines tip_lines(const DisplayFrame& frame, const Vec3& ball_G, double surface_z_G, double floor_z_G) noexcept;

}  // namespace telenano::viewer
