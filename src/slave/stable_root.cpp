#include "telenano/slave/stable_root.hpp"

#include <algorithm>
#include <cmath>

namespace telenano::slave {
namespace {

constexpr double kResidualTolerance = 1e-13;  // [m]: 0.1 pm of gap, ~1 pN at kz = 8 N/m
constexpr int kMaxBracketSteps = 80;
constexpr int kMaxRefineSteps = 60;

// dr/dg = 1 - c df/dg where the force's slope is known and the root is
// stable there (> 0); otherwise the caller's fallback.
double residual_slope(bool known, double force_slope, double c, double fallback) noexcept {
  const double r = 1.0 - c * force_slope;
  return known && r > 0.0 && std::isfinite(r) ? r : fallback;
}

}  // namespace

StableRoot find_stable_root(const ForceBranch& force, double g, const StableRootOptions& o) noexcept {
  StableRoot out;
  out.slope = o.slope;
  const double g0 = o.g0, c = o.compliance, lo = o.lo, hi = o.hi;
  auto eval = [&](double x, ForceAt& fx) {
    fx = force.at(x);
    ++out.evaluations;
    return x - g0 - c * fx.f;
  };
  auto set_root = [&](double x, const ForceAt& fx) {
    out.found = true;
    out.gap = x;
    out.force = fx;
  };
  double ga = std::clamp(g, lo, hi);
  ForceAt fa_at;
  double ra = 0.0;
  if (o.start != nullptr && ga == g) {
    fa_at = *o.start;
    ra = ga - g0 - c * fa_at.f;
  } else {
    ra = eval(ga, fa_at);
  }
  if (std::abs(ra) < kResidualTolerance) {
    set_root(ga, fa_at);
    return out;
  }
  // Downhill in energy is against the sign of r (dE/dg = r / c); the first
  // sign change met that way is a root where r rises: a stable equilibrium.
  // The first step is Newton's on the exact slope when the force gives it
  // (from a warm start it lands within the tolerance), else on the last
  // equilibrium's; capped near a fold, where the slope vanishes.
  const double dir = ra > 0.0 ? -1.0 : 1.0;
  const double slope_a = residual_slope(fa_at.slope_known, fa_at.slope, c, o.slope);
  double step = std::abs(ra) / std::max(slope_a, 0.25);
  if (o.start != nullptr && o.curvature_known && slope_a > 0.25) {
    // From the last equilibrium with the force's curvature estimated from
    // the last two: the root of r's quadratic model, whose error is third
    // order in the motion (Newton's is second order, and at the stage's
    // noise of ~0.1 nm a substep it misses the 1e-13 m tolerance).
    const double r2 = -c * o.curvature;
    const double disc = slope_a * slope_a - 2.0 * r2 * ra;
    if (disc > 0.0) step = std::abs(2.0 * ra / (slope_a + std::sqrt(disc)));
  }
  double gb = ga, rb = ra;
  ForceAt fb_at = fa_at;
  bool bracketed = false;
  for (int k = 0; k < kMaxBracketSteps; ++k) {
    gb = ga + dir * step;
    bool at_end = false;
    if (gb <= lo) {
      gb = lo;
      at_end = true;
    } else if (gb >= hi) {
      gb = hi;
      at_end = true;
    }
    rb = eval(gb, fb_at);
    if (std::abs(rb) < kResidualTolerance) {
      out.slope = residual_slope(fb_at.slope_known, fb_at.slope, c, o.slope);
      set_root(gb, fb_at);
      return out;
    }
    if ((rb > 0.0) != (ra > 0.0)) {
      bracketed = true;
      break;
    }
    if (at_end) return out;  // the branch ends before an equilibrium: change state
    // Still downhill. Newton again where the slope is known and the root
    // stable (on the concave side of a root it undershoots, so it cannot pass
    // it); else extrapolate the secant when it makes progress, else widen.
    double next = 0.0;
    const double slope_b = residual_slope(fb_at.slope_known, fb_at.slope, c, 0.0);
    if (slope_b > 0.0) {
      next = std::abs(rb) / std::max(slope_b, 0.25);
    } else {
      const double progress = std::abs(ra) - std::abs(rb);
      next = 4.0 * step;
      if (progress > 0.0) next = std::clamp(1.2 * std::abs(rb) * step / progress, step, 16.0 * step);
    }
    ga = gb;
    ra = rb;
    fa_at = fb_at;
    step = next;
  }
  if (!bracketed) {
    out.converged = false;
    set_root(gb, fb_at);
    return out;
  }
  // Root in [ga, gb]: Newton from the last point where it stays inside the
  // bracket, Illinois false position otherwise.
  double fa = ra, fb = rb, a = ga, b = gb;
  int side = 0;
  double x = b, fx = fb;
  ForceAt fx_at = fb_at;
  for (int k = 0; k < kMaxRefineSteps && std::abs(fx) >= kResidualTolerance; ++k) {
    const double lo_ab = std::min(a, b), hi_ab = std::max(a, b);
    const double slope_x = residual_slope(fx_at.slope_known, fx_at.slope, c, 0.0);
    bool newton = false;
    double next = 0.0;
    if (slope_x > 0.0) {
      next = x - fx / slope_x;
      newton = next > lo_ab && next < hi_ab;
    }
    if (!newton) {
      next = (a * fb - b * fa) / (fb - fa);
      if (!(next > lo_ab && next < hi_ab)) next = 0.5 * (a + b);
    }
    x = next;
    fx = eval(x, fx_at);
    if ((fx > 0.0) == (fb > 0.0)) {
      b = x;
      fb = fx;
      if (!newton && side == -1) fa *= 0.5;
      side = newton ? 0 : -1;
    } else {
      a = x;
      fa = fx;
      if (!newton && side == 1) fb *= 0.5;
      side = newton ? 0 : 1;
    }
    if (std::abs(b - a) < 1e-18) break;
  }
  const double secant = (rb - ra) / (gb - ga);
  out.slope =
      residual_slope(fx_at.slope_known, fx_at.slope, c, secant > 0.0 && std::isfinite(secant) ? secant : o.slope);
  set_root(x, fx_at);
  return out;
}

}  // namespace telenano::slave
