// The stable equilibrium of a compliant probe on one branch of a contact
// force law: the first root of r(g) = g - g0 - c f(g) met walking downhill in
// the energy (g - g0)^2 / (2 c) - integral f dg, where r rises (a minimum).
// Bracketing steps (Newton where the force's slope is known, else secant or
// widening), then Newton or Illinois false position inside the bracket.
// docs/slave.md (Tip-surface equilibrium) explains the continuation it serves.
#pragma once

#include <limits>

namespace telenano::slave {

// A force law's value at one separation g.
struct ForceAt {
  double f = 0.0;           // normal force [N], > 0 repulsive
  double slope = 0.0;       // df/dg [N/m] (< 0: repulsion grows as the gap closes)
  double radius = 0.0;      // contact radius [m], 0 where there is none
  bool slope_known = true;  // `slope` is exact
};

// One branch of a force law, as the walk evaluates it. Real-time safe.
class ForceBranch {
 public:
  virtual ~ForceBranch() = default;
  virtual ForceAt at(double gap) const noexcept = 0;
};

struct StableRootOptions {
  double g0 = 0.0;                                       // separation of the probe under no force [m]
  double compliance = 0.0;                               // c: the probe's compliance along the normal [m/N], > 0
  double lo = -std::numeric_limits<double>::infinity();  // the branch's range [m]
  double hi = std::numeric_limits<double>::infinity();
  const ForceAt* start = nullptr;  // the force at the start gap when known (a kept equilibrium)
  double slope = 1.0;              // dr/dg [-] where the force gives none (the last equilibrium's)
  double curvature = 0.0;          // d2f/dg2 near the start [N/m^2], with a known start only
  bool curvature_known = false;
};

struct StableRoot {
  // false: the branch's range ends (at lo or hi) before a stable root, and
  // the caller changes state; gap and force are then not set.
  bool found = false;
  double gap = 0.0;       // the root [m] (|r| < 1e-13 m), or the last iterate when not converged
  ForceAt force;          // f there
  double slope = 1.0;     // dr/dg there [-] (options.slope where not measured)
  int evaluations = 0;    // force evaluations [-]
  bool converged = true;  // false: no sign change within the bracketing steps (found stays true)
};

// Walks from `gap` [m] (clamped to [lo, hi]) to the stable root.
// Real-time safe: noexcept, no allocation, bounded work.
StableRoot find_stable_root(const ForceBranch& force, double gap, const StableRootOptions& options) noexcept;

}  // namespace telenano::slave
