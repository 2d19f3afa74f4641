// A rod as a chain of elastic beam segments lying on the substrate: the
// quasi-static equilibrium of its nodes under bending, stretching and
// Coulomb friction (docs/objects.md, "Bending rods"). Private to the module;
// fixed size, real-time safe (no allocation).
#pragma once

#include <array>
#include <cstddef>

#include "telenano/core/math.hpp"

namespace telenano::objects::chain {

inline constexpr std::size_t kMaxSegments = 12;
inline constexpr std::size_t kMaxNodes = kMaxSegments + 1;

struct Chain {
  std::size_t segments = 0;                 // n, in [1, kMaxSegments]
  std::array<Vec2, kMaxNodes> x{};          // node positions in the substrate plane [m]
  std::array<double, kMaxNodes> hold{};     // friction each node holds, mu N' over its share of the length [N]
  std::array<double, kMaxSegments> rest{};  // segment rest lengths [m]
  double bending_stiffness = 0.0;           // EI [N m^2]
  double axial_stiffness = 0.0;             // EA [N]
};

// The chain's bend at joint i in [1, n - 1]: the turn from segment i - 1 to i [rad].
double turn(const Chain& c, std::size_t i) noexcept;
// Bending strain at joint i, r theta / l_mean (curvature times the outer radius r [m]) [-].
double joint_strain(const Chain& c, std::size_t i, double outer_radius) noexcept;
// Elastic force on node k from the bending and stretching of the chain [N].
Vec2 elastic_force(const Chain& c, std::size_t k) noexcept;

// The tip's push: the point at fraction t of segment `segment` is carried
// along the unit lateral direction `dir` until its coordinate along dir is
// `target` [m]; it slides freely across dir.
struct Push {
  std::size_t segment = 0;
  double t = 0.5;  // [-], in [0, 1]
  Vec2 dir{1.0, 0.0};
  double target = 0.0;  // [m]
};

// The pushed point's coordinate along the push [m].
double pushed_coordinate(const Chain& c, const Push& p) noexcept;

struct RelaxReport {
  double largest_move = 0.0;  // of a free node [m]
  std::size_t moved = 0;      // free nodes that slid
};

// Moves the nodes to where bending and stretching (and the push, if any)
// balance their friction (a node slides only where the elastic force
// exceeds what it holds): Newton steps on the energy linearised about the
// nodes, the friction's dissipation by iteratively reweighted least squares,
// the push as a stiff spring on the pushed point along its direction.
RelaxReport relax(Chain& c, const Push* push, int newton_steps) noexcept;

}  // namespace telenano::objects::chain
