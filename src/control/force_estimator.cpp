#include "telenano/control/force_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::control {

const char* to_string(ForceFilter mode) noexcept {
  switch (mode) {
    case ForceFilter::kOff: return "off";
    case ForceFilter::kKalman: return "kalman";
  }
  return "unknown";
}

ForceFilter parse_force_filter(const std::string& name, const std::string& text) {
  if (text == "off") return ForceFilter::kOff;
  if (text == "kalman") return ForceFilter::kKalman;
  throw InvalidParameter(name, text, "must be off or kalman");
}

void validate(const ForceEstimatorParams& p) {
  require_positive("force_filter.tracking_index", p.tracking_index);
  require_non_negative("force_filter.gate", p.gate);
  require_non_negative("force_filter.free_lateral_tracking_index", p.free_lateral_tracking_index);
  if (p.mode != ForceFilter::kKalman) return;
  static constexpr const char* kAxes[3] = {"force_filter.measurement_noise.x", "force_filter.measurement_noise.y",
                                           "force_filter.measurement_noise.z"};
  for (int a = 0; a < 3; ++a) require_positive(kAxes[a], p.measurement_noise[a]);
}

AlphaBeta steady_state_gains(double lambda) noexcept {
  const double r = std::sqrt(lambda * lambda + 8.0 * lambda);
  return {-(lambda * lambda + 8.0 * lambda - (lambda + 4.0) * r) / 8.0,
          (lambda * lambda + 4.0 * lambda - lambda * r) / 4.0};
}

double group_delay_ticks(const AlphaBeta& g, double omega_T) noexcept {
  // H = N/D with N = z (alpha z + beta - alpha), D = z^2 + (alpha + beta - 2) z + 1 - alpha;
  // arg H = arg N - arg D and d(arg P)/d omega = Re(z P'(z) / P(z)) on z = e^{j omega T};
  // the group delay is -d(arg H)/d omega.
  const std::complex<double> z = std::polar(1.0, omega_T);
  const double a = g.alpha, b = g.beta;
  const std::complex<double> n = a * z + (b - a);  // N / z
  const std::complex<double> zn = 1.0 + a * z / n;
  const std::complex<double> d = z * z + (a + b - 2.0) * z + (1.0 - a);
  const std::complex<double> zd = (2.0 * z * z + (a + b - 2.0) * z) / d;
  return std::real(zd) - std::real(zn);
}

double max_group_delay_ticks(const AlphaBeta& g, double band_hz, double dt) noexcept {
  constexpr int kPoints = 1000;
  double worst = 0.0;
  for (int i = 1; i <= kPoints; ++i) {
    const double f = band_hz * i / kPoints;
    worst = std::max(worst, group_delay_ticks(g, 2.0 * kPi * f * dt));
  }
  return worst;
}

Vec3 ForceEstimator::rate() const noexcept { return Vec3(axes_[0].v, axes_[1].v, axes_[2].v); }

namespace {
// The steady state's posterior covariance for noise variance r and tick t
// (Bar-Shalom et al., Sec. 6.5): alpha r, beta r / t, beta (alpha - beta/2) / ((1 - alpha) t^2) r.
void steady_covariance(const AlphaBeta& g, double r, double t, double& pxx, double& pxv, double& pvv) noexcept {
  pxx = g.alpha * r;
  pxv = t > 0.0 ? g.beta * r / t : 0.0;
  pvv = t > 0.0 ? g.beta * (g.alpha - 0.5 * g.beta) / ((1.0 - g.alpha) * t * t) * r : 0.0;
}
}  // namespace

double ForceEstimator::tracking_index(const ForceEstimatorParams& p, int a) const noexcept {
  return a < 2 && !in_contact_ && p.free_lateral_tracking_index > 0.0 ? p.free_lateral_tracking_index
                                                                      : p.tracking_index;
}

void ForceEstimator::start_axis(const ForceEstimatorParams& p, int a, double z, double t) noexcept {
  // On the measurement, the rate unknown afresh (0), the covariance the steady
  // state's: the gains, and so the delay, are the settled filter's from this tick on.
  Axis& ax = axes_[static_cast<std::size_t>(a)];
  ax.x = z;
  ax.v = 0.0;
  steady_covariance(steady_state_gains(tracking_index(p, a)), p.measurement_noise[a] * p.measurement_noise[a], t,
                    ax.pxx, ax.pxv, ax.pvv);
}

const Vec3& ForceEstimator::update(const ForceEstimatorParams& p, const Vec3& z, bool in_contact, double dt,
                                   bool fresh) noexcept {
  last_reset_ = false;
  if (p.mode == ForceFilter::kOff) {
    f_ = z;
    initialized_ = true;
    in_contact_ = in_contact;
    return f_;
  }
  if (!initialized_) {
    in_contact_ = in_contact;
    for (int a = 0; a < 3; ++a) start_axis(p, a, z[a], dt);
    f_ = z;
    age_ = 0.0;
    initialized_ = true;
    return f_;
  }
  age_ += dt;
  if (!fresh) return f_;
  const double t = age_;
  age_ = 0.0;
  // A change of contact is a step of the force on every axis (jump-in, pull-off).
  const bool contact_step = p.reset_on_contact_change && in_contact != in_contact_;
  in_contact_ = in_contact;
  if (contact_step) ++contact_resets_;
  for (int a = 0; a < 3; ++a) {
    Axis& ax = axes_[static_cast<std::size_t>(a)];
    const double sigma_w = p.measurement_noise[a];
    const double r = sigma_w * sigma_w;
    // Predict: F = [1 t; 0 1], Q = sigma_a^2 [t^4/4 t^3/2; t^3/2 t^2], sigma_a = lambda sigma_w / t^2.
    const double q = t > 0.0 ? tracking_index(p, a) * sigma_w / (t * t) : 0.0;
    const double q2 = q * q;
    const double x = ax.x + t * ax.v;
    const double pxx = ax.pxx + 2.0 * t * ax.pxv + t * t * ax.pvv + q2 * t * t * t * t / 4.0;
    const double pxv = ax.pxv + t * ax.pvv + q2 * t * t * t / 2.0;
    const double pvv = ax.pvv + q2 * t * t;
    const double innovation = z[a] - x;
    const double s = pxx + r;
    if (contact_step || (p.gate > 0.0 && innovation * innovation > p.gate * p.gate * s)) {
      // A real step: start again on the measurement.
      if (!contact_step) ++gate_resets_;
      last_reset_ = true;
      start_axis(p, a, z[a], t);
      continue;
    }
    const double kx = pxx / s, kv = pxv / s;
    ax.x = x + kx * innovation;
    ax.v += kv * innovation;
    ax.pxx = (1.0 - kx) * pxx;
    ax.pxv = (1.0 - kx) * pxv;
    ax.pvv = pvv - kv * pxv;
  }
  f_ = Vec3(axes_[0].x, axes_[1].x, axes_[2].x);
  return f_;
}

}  // namespace telenano::control
