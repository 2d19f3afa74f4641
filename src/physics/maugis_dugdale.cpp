#include "telenano/physics/maugis_dugdale.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::physics {
namespace {

// The contact branch is evaluated in theta = acos(1/m) in (0, pi/2): then
// m = sec(theta), sqrt(m^2 - 1) = tan(theta), and one sincos gives all the
// transcendental parts. theta -> 0 is the large-contact (JKR-like) end,
// theta -> pi/2 the junction with the non-contact branch.
struct BranchEval {
  double A, P, delta;     // contact radius, load, indentation
  double dA, dP, ddelta;  // their derivatives with respect to theta
  double m;               // sec(theta)
};

// tan(theta) - theta without the cancellation of small theta (series to
// theta^11; the next term is below 1e-15 relative for theta < 0.05).
double tan_minus_theta(double theta, double tan_theta) noexcept {
  if (theta >= 0.05) return tan_theta - theta;
  const double t2 = theta * theta;
  return theta * t2 *
         (1.0 / 3.0 + t2 * (2.0 / 15.0 + t2 * (17.0 / 315.0 + t2 * (62.0 / 2835.0 + t2 * (1382.0 / 155925.0)))));
}

BranchEval eval_branch(double lambda, double theta) noexcept {
  const double s = std::sin(theta);
  const double c = std::cos(theta);
  const double T = s / c;
  const double m = 1.0 / c;
  const double m2 = m * m;
  const double m_minus_1 = s * s / ((1.0 + c) * c);  // sec - 1 without cancellation
  // Coefficients of eq. (i) written as a2 A^2 + a1 A = 1.
  const double f2 = tan_minus_theta(theta, T) + T * T * theta;  // (m^2-2) theta + tan
  const double f1 = T * theta - m_minus_1;                      // tan theta - m + 1
  const double k1 = 4.0 / 3.0 * lambda * lambda;
  const double a2 = 0.5 * lambda * f2;
  const double a1 = k1 * f1;
  const double disc = std::sqrt(a1 * a1 + 4.0 * a2);
  const double A = 2.0 / (a1 + disc);  // the positive root, cancellation-free
  const double da2 = lambda * (m2 * T * theta + T * T);
  const double da1 = k1 * (m2 * theta - T * m_minus_1);
  const double dA = -A * (A * da2 + da1) / disc;  // implicit derivative of (i); 2 a2 A + a1 = disc
  const double g = T + m2 * theta;
  BranchEval e;
  e.A = A;
  e.dA = dA;
  e.m = m;
  e.P = A * A * (A - lambda * g);
  e.delta = A * (A - 4.0 / 3.0 * lambda * T);
  e.ddelta = 2.0 * A * dA - 4.0 / 3.0 * lambda * (dA * T + A * m2);
  e.dP = 3.0 * A * A * dA - lambda * (2.0 * A * dA * g + A * A * m2 * (2.0 + 2.0 * T * theta));
  return e;
}

constexpr double kHalfPi = 0.5 * kPi;
// Closest approach to the junction used for the contact branch: at
// pi/2 - 1e-12 the contact radius is ~1e-12 C, far below any resolution.
constexpr double kThetaJunction = kHalfPi - 1e-12;
// There the derivatives are round-off (cos theta has 4 correct digits); signs
// of derivatives near the junction are read at this safer point instead.
constexpr double kThetaProbe = kHalfPi - 1e-7;
// Largest q = sqrt(Deltabar - delta_start) in the table (Deltabar ~ 1e4).
constexpr double kQMax = 100.0;
// Scale of the table's map u = q / (q + kQ0).
constexpr double kQ0 = 4.0;
// A Newton correction smaller than this (relative to theta) is applied to
// first order only: its neglected second-order term is < 1e-14 relative.
constexpr double kFastStep = 1e-7;

// Root of f(theta) = target on [lo, hi] for f monotone decreasing in theta
// (both Deltabar and Pbar on their stable parts), by safeguarded Newton:
// Newton steps, bisection whenever a step would leave the bracket.
template <class Value>
double solve_decreasing(double lambda, double target, double lo, double hi, double theta, Value value) noexcept {
  for (int it = 0; it < 200; ++it) {
    const BranchEval e = eval_branch(lambda, theta);
    double f = 0.0, df = 0.0;
    value(e, f, df);
    f -= target;
    if (f > 0.0)
      lo = theta;
    else
      hi = theta;
    double next = (df != 0.0) ? theta - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - theta) <= 1e-15 * theta || hi - lo <= 1e-16 * hi) return next;
    theta = next;
  }
  return theta;
}

void delta_value(const BranchEval& e, double& f, double& df) noexcept {
  f = e.delta;
  df = e.ddelta;
}
void load_value(const BranchEval& e, double& f, double& df) noexcept {
  f = e.P;
  df = e.dP;
}

// Zero of g(theta) on [lo, hi] by bisection, where g(lo) < 0 < g(hi).
template <class G>
double bisect_sign(double lo, double hi, G g) {
  for (int it = 0; it < 200 && hi - lo > 1e-17 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (g(mid) < 0.0)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

MaugisDugdale::MaugisDugdale(double lambda, std::size_t table_nodes) : lambda_(require_positive("lambda", lambda)) {
  // Beyond these the double-precision parametrisation degrades (theta or
  // pi/2 - theta approach 1e-12); DMT and JKR are then exact to < 1e-7.
  if (lambda_ < 1e-6 || lambda_ > 1e5)
    throw InvalidParameter("lambda", lambda_, "must lie in [1e-6, 1e5] (use DMT or JKR beyond)");
  if (table_nodes < 64) throw InvalidParameter("table_nodes", static_cast<double>(table_nodes), "must be >= 64");
  h0_ = 2.0 / (kPi * lambda_);
  c_star_ = 8.0 * lambda_ / (3.0 * kPi);

  // Junction: the non-contact relation at zero central gap, a quadratic in C.
  {
    const double qa = lambda_ * kPi / 4.0;
    const double qb = 4.0 / 3.0 * lambda_ * lambda_ * (kHalfPi - 1.0);
    pts_.C_junction = 2.0 / (qb + std::sqrt(qb * qb + 4.0 * qa));
    pts_.delta_junction = -4.0 / 3.0 * lambda_ * pts_.C_junction;
    pts_.P_junction = -0.5 * kPi * lambda_ * pts_.C_junction * pts_.C_junction;
  }

  // Small theta end used to bracket everything: theta where Deltabar is huge.
  const double theta_floor = 1e-9 * std::min(1.0, 1.0 / lambda_);

  // Load-controlled pull-off: dP/dtheta changes sign from < 0 (large contact)
  // to > 0 (near the junction).
  // For small lambda the minimum is so flat (P_junction - P_c ~ 1e-11 at
  // lambda = 1e-4) that dP/dtheta near the junction is round-off; bisection
  // then still lands on a point whose Pbar equals the minimum to ~1e-15.
  auto dP = [&](double th) { return eval_branch(lambda_, th).dP; };
  if (!(dP(theta_floor) < 0.0))
    throw Error("MaugisDugdale: pull-off not bracketed for lambda = " + std::to_string(lambda_));
  const double theta_c = bisect_sign(theta_floor, kThetaProbe, dP);
  {
    const BranchEval e = eval_branch(lambda_, theta_c);
    pts_.P_c = e.P;
    pts_.A_c = e.A;
    pts_.delta_c = e.delta;
    pts_.m_c = e.m;
  }

  // Displacement-controlled jump-off: on the non-contact branch when its
  // maximum separation (C = Cstar) comes before the junction, else the fold of
  // Deltabar on the contact branch.
  pts_.off_on_noncontact = c_star_ < pts_.C_junction;
  if (pts_.off_on_noncontact) {
    theta_start_ = kThetaJunction;
    pts_.delta_off = -(h0_ + 0.5 * c_star_ * c_star_);
    pts_.P_off = -0.5 * kPi * lambda_ * c_star_ * c_star_;
    pts_.A_off = 0.0;
  } else {
    auto dD = [&](double th) { return eval_branch(lambda_, th).ddelta; };
    if (!(dD(theta_floor) < 0.0))
      throw Error("MaugisDugdale: jump-off not bracketed for lambda = " + std::to_string(lambda_));
    // Right at the transition (Cstar = C_junction) the fold sits at the junction.
    theta_start_ = dD(kThetaProbe) > 0.0 ? bisect_sign(theta_floor, kThetaProbe, dD) : kThetaJunction;
    const BranchEval e = eval_branch(lambda_, theta_start_);
    pts_.delta_off = e.delta;
    pts_.P_off = e.P;
    pts_.A_off = e.A;
  }
  delta_start_ = eval_branch(lambda_, theta_start_).delta;
  delta_cap_ = delta_start_ + kQMax * kQMax;

  // theta at the cap, bracketed by halving from theta_start_.
  double lo = theta_start_;
  while (eval_branch(lambda_, lo).delta < delta_cap_) {
    lo *= 0.5;
    if (lo < 1e-300) throw Error("MaugisDugdale: indentation range not bracketed");
  }
  theta_low_ = solve_decreasing(lambda_, delta_cap_, lo, theta_start_, 0.5 * (lo + theta_start_), delta_value);

  // Table of theta over u = q/(q + q0) on [0, u_max], q = sqrt(Deltabar - delta_start).
  const double u_max = kQMax / (kQMax + kQ0);
  u_step_ = u_max / static_cast<double>(table_nodes - 1);
  theta_.resize(table_nodes);
  dtheta_.resize(table_nodes);
  auto exact_theta = [&](double u) {
    const double q = kQ0 * u / (1.0 - u);
    if (q <= 0.0) return theta_start_;
    return solve_decreasing(lambda_, delta_start_ + q * q, theta_low_, theta_start_, 0.5 * (theta_low_ + theta_start_),
                            delta_value);
  };
  for (std::size_t i = 0; i < table_nodes; ++i) {
    const double u = u_step_ * static_cast<double>(i);
    const double q = kQ0 * u / (1.0 - u);
    const double dq_du = kQ0 / ((1.0 - u) * (1.0 - u));
    const double th = exact_theta(u);
    const double residual = eval_branch(lambda_, th).delta - (delta_start_ + q * q);
    if (!(std::fabs(residual) <= 1e-9 * (1.0 + q * q)))
      throw Error("MaugisDugdale: attached branch not monotone for lambda = " + std::to_string(lambda_));
    double dth_dq;
    if (i == 0) {
      // At the fold Deltabar - delta_start ~ (1/2) D'' (theta - theta_f)^2, and
      // at the junction Deltabar - delta_junction ~ (pi/2 - theta)^2 too (A ~ C
      // cos theta ~ sqrt(Deltabar - delta_junction)), so theta(q) has a finite
      // slope at q = 0 while dDeltabar/dtheta = 0: take it from two solved
      // points by a one-sided second-order difference.
      const double h = 1e-4;
      const double t1 = exact_theta(h / (h + kQ0)) - th;
      const double t2 = exact_theta(2.0 * h / (2.0 * h + kQ0)) - th;
      dth_dq = (4.0 * t1 - t2) / (2.0 * h);
    } else {
      dth_dq = 2.0 * q / eval_branch(lambda_, th).ddelta;
    }
    theta_[i] = th;
    dtheta_[i] = dth_dq * dq_du;
  }
  for (std::size_t i = 0; i + 1 < table_nodes; ++i) {
    const double u = u_step_ * (static_cast<double>(i) + 0.5);
    const double q = kQ0 * u / (1.0 - u);
    const double exact = exact_theta(u);
    table_error_ = std::max(table_error_, std::fabs(table_theta(delta_start_ + q * q) - exact) / exact);
  }
  // Near the transition lambda (between 0.9 and 1: fold at the junction) the table is
  // coarser there and the Newton fallback of contact_fast() does more work.
  if (!(table_error_ < 0.1))
    throw Error("MaugisDugdale: starting-guess table inaccurate: " + std::to_string(table_error_) + " lambda " +
                std::to_string(lambda_));

  // Jump-in at Deltabar = -h0: the attached point there.
  pts_.delta_in = -h0_;
  const MdDisplacementPoint in = attached_point(-h0_);
  pts_.P_in = in.P;
  pts_.A_in = in.A;
}

MdBranchPoint MaugisDugdale::contact_point(double m) const noexcept {
  const double mm = (m > 1.0 + 1e-12) ? m : 1.0 + 1e-12;  // NaN lands here too
  const double theta = std::isinf(mm) ? kThetaJunction : std::acos(1.0 / mm);
  const BranchEval e = eval_branch(lambda_, std::min(theta, kThetaJunction));
  return {e.A, e.P, e.delta, e.m};
}

MdBranchPoint MaugisDugdale::solve_load(double load_bar) const {
  require_finite("load", load_bar);
  if (load_bar < pts_.P_c)
    throw InvalidParameter("load", load_bar,
                           "is below the pull-off load " + std::to_string(pts_.P_c) + " (the sphere has separated)");
  const double theta_c = std::acos(1.0 / pts_.m_c);
  const double lo = theta_low_;
  if (eval_branch(lambda_, lo).P < load_bar) throw InvalidParameter("load", load_bar, "is beyond the model's range");
  const double th = solve_decreasing(lambda_, load_bar, lo, theta_c, 0.5 * (lo + theta_c), load_value);
  const BranchEval e = eval_branch(lambda_, th);
  return {e.A, e.P, e.delta, e.m};
}

double MaugisDugdale::table_theta(double delta_bar) const noexcept {
  const double q = std::sqrt(std::max(delta_bar - delta_start_, 0.0));
  const double u = q / (q + kQ0);
  const double x = u / u_step_;
  const std::size_t last = theta_.size() - 2;
  const std::size_t k = std::min(static_cast<std::size_t>(x), last);
  const double t = std::min(x - static_cast<double>(k), 1.0);
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
  const double h10 = t3 - 2.0 * t2 + t;
  const double h01 = -2.0 * t3 + 3.0 * t2;
  const double h11 = t3 - t2;
  return h00 * theta_[k] + h10 * u_step_ * dtheta_[k] + h01 * theta_[k + 1] + h11 * u_step_ * dtheta_[k + 1];
}

MdDisplacementPoint MaugisDugdale::noncontact_point(double delta_bar) const noexcept {
  // Stable root of -Deltabar = h0 - C^2/2 + Cstar C (the one with C >= Cstar).
  const double disc = std::max(c_star_ * c_star_ + 2.0 * (h0_ + delta_bar), 0.0);
  const double root = std::sqrt(disc);
  const double C = c_star_ + root;
  MdDisplacementPoint p;
  p.P = -0.5 * kPi * lambda_ * C * C;
  p.C = C;
  // dC/dDeltabar = 1/root: infinite at the fold itself, kept finite there.
  p.dP = -kPi * lambda_ * C / std::max(root, 1e-150);
  p.attached = true;
  return p;
}

MdDisplacementPoint MaugisDugdale::contact_fast(double delta_bar) const noexcept {
  const double theta0 = std::clamp(table_theta(delta_bar), theta_low_, theta_start_);
  const BranchEval e = eval_branch(lambda_, theta0);
  const double step = (e.ddelta != 0.0) ? (delta_bar - e.delta) / e.ddelta : 0.0;
  MdDisplacementPoint p;
  p.attached = true;
  if (std::fabs(step) <= kFastStep * theta0) {
    // One Newton step, applied to first order: error O(step^2) < 1e-14.
    p.P = e.P + e.dP * step;
    p.A = std::max(e.A + e.dA * step, 0.0);
    // d(A m)/dtheta = m (dA + A tan theta); C stays finite at the junction.
    const double tan_theta = std::sqrt(std::max(e.m * e.m - 1.0, 0.0));
    p.C = std::max(e.A * e.m + e.m * (e.dA + e.A * tan_theta) * step, 0.0);
    p.dP = e.ddelta != 0.0 ? e.dP / e.ddelta : 0.0;  // at theta0: off by O(step) < 1e-7 relative
    return p;
  }
  return contact_newton(delta_bar);  // rare: far from the table's guess
}

MdDisplacementPoint MaugisDugdale::contact_newton(double delta_bar) const noexcept {
  const double th =
      solve_decreasing(lambda_, delta_bar, theta_low_, theta_start_, 0.5 * (theta_low_ + theta_start_), delta_value);
  const BranchEval e = eval_branch(lambda_, th);
  MdDisplacementPoint p;
  p.P = e.P;
  p.A = e.A;
  p.C = e.A * e.m;
  p.dP = e.ddelta != 0.0 ? e.dP / e.ddelta : 0.0;
  p.attached = true;
  return p;
}

MdDisplacementPoint MaugisDugdale::attached_point(double delta_bar) const noexcept {
  const double d = std::clamp(delta_bar, pts_.delta_off, delta_cap_);
  if (pts_.off_on_noncontact && d < delta_start_) return noncontact_point(d);
  return contact_fast(d);
}

template <bool Fast>
MdDisplacementPoint MaugisDugdale::evaluate(double delta_bar, MdContactState& state) const noexcept {
  MdDisplacementPoint p;
  if (std::isnan(delta_bar)) {
    ++state.invalid_inputs;  // safe answer: no force, state kept
    p.attached = state.attached;
    return p;
  }
  if (delta_bar > delta_cap_) {
    ++state.clamped_inputs;
    delta_bar = delta_cap_;
  }
  const bool was = state.attached;
  if (!state.attached && delta_bar >= pts_.delta_in)
    state.attached = true;  // jump in
  else if (state.attached && delta_bar < pts_.delta_off)
    state.attached = false;  // jump off
  if (state.attached) {
    if (pts_.off_on_noncontact && delta_bar < delta_start_)
      p = noncontact_point(delta_bar);
    else
      p = Fast ? contact_fast(delta_bar) : contact_newton(delta_bar);
  }
  p.attached = state.attached;
  p.jumped = state.attached != was;
  return p;
}

MdDisplacementPoint MaugisDugdale::force(double delta_bar, MdContactState& state) const noexcept {
  return evaluate<true>(delta_bar, state);
}

MdDisplacementPoint MaugisDugdale::force_newton(double delta_bar, MdContactState& state) const noexcept {
  return evaluate<false>(delta_bar, state);
}

// ---- SI wrapper ------------------------------------------------------------

double lennard_jones_dugdale_stress(double work_of_adhesion, double z0) noexcept {
  return 16.0 * work_of_adhesion / (9.0 * std::sqrt(3.0) * z0);
}

double maugis_lambda(double sigma0, double radius, double work_of_adhesion, double K) noexcept {
  return 2.0 * sigma0 * std::cbrt(radius / (kPi * work_of_adhesion * K * K));
}

namespace {

double resolve_sigma0(const MaugisDugdaleParameters& p) {
  require_positive("work_of_adhesion", p.work_of_adhesion);
  const bool has_sigma = p.sigma0 != 0.0;
  const bool has_z0 = p.z0 != 0.0;
  if (has_sigma == has_z0) throw InvalidParameter("sigma0", p.sigma0, "give exactly one of sigma0 and z0");
  if (has_sigma) return require_positive("sigma0", p.sigma0);
  return lennard_jones_dugdale_stress(p.work_of_adhesion, require_positive("z0", p.z0));
}

double resolve_lambda(const MaugisDugdaleParameters& p, double e_star, double sigma0) {
  require_positive("radius", p.radius);
  return maugis_lambda(sigma0, p.radius, p.work_of_adhesion, contact_modulus_K(e_star));
}

}  // namespace

MaugisDugdaleContact::MaugisDugdaleContact(const MaugisDugdaleParameters& params)
    : units_(),
      e_star_(physics::reduced_modulus(params.tip, params.sample, "tip", "sample")),
      sigma0_(resolve_sigma0(params)),
      model_(resolve_lambda(params, e_star_, sigma0_)) {
  units_ = adhesive_units(params.radius, params.work_of_adhesion, contact_modulus_K(e_star_));
}

ContactForce MaugisDugdaleContact::force(double separation, MdContactState& state) const noexcept {
  const MdDisplacementPoint p = model_.force(-separation / units_.displacement, state);
  return {p.P * units_.force, p.A * units_.radius, p.attached, p.jumped};
}

}  // namespace telenano::physics
