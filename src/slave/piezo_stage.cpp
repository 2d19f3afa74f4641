#include "telenano/slave/piezo_stage.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::slave {
namespace {

// Creep time constants sit 0.75 decade above t0 10^i: that offset centres the
// ripple of the sum of exponentials about gamma lg(t / t0) (+-0.02 gamma).
constexpr double kCreepDecadeOffset = 0.75;

// Closed-form h after a rise dw > 0 of the free stroke, from h (any sign).
double bouc_wen_rise(double alpha, double beta, double gamma, double h, double dw) noexcept {
  if (h < 0.0) {
    // dh/dw = alpha - (beta - gamma) h > 0: h rises towards 0 (and beyond).
    const double k = beta - gamma;
    double dw_to_zero = 0.0;
    if (k == 0.0) {
      dw_to_zero = -h / alpha;
    } else {
      // h(w) = alpha/k + (h0 - alpha/k) exp(-k dw) reaches 0 at dw = ln(1 - k h0 / alpha) / k.
      dw_to_zero = std::log1p(-k * h / alpha) / k;
    }
    if (!(dw_to_zero < dw)) {
      if (k == 0.0) return h + alpha * dw;
      const double hs = alpha / k;
      return hs + (h - hs) * std::exp(-k * dw);
    }
    h = 0.0;
    dw -= dw_to_zero;
  }
  const double k = beta + gamma;
  if (k == 0.0) return h + alpha * dw;
  const double hs = alpha / k;
  return hs + (h - hs) * std::exp(-k * dw);
}

std::string axis_name(std::size_t a, const char* field) {
  static constexpr const char* kNames[3] = {"x", "y", "z"};
  return std::string("stage.") + kNames[a] + "." + field;
}

}  // namespace

double bouc_wen_update(const BoucWenParameters& p, double h, double dw) noexcept {
  if (!(dw != 0.0) || p.alpha == 0.0) return p.alpha == 0.0 ? 0.0 : h;
  // The law is odd in (w, h): a fall of the stroke is a rise of -w with -h.
  if (dw > 0.0) return bouc_wen_rise(p.alpha, p.beta, p.gamma, h, dw);
  return -bouc_wen_rise(p.alpha, p.beta, p.gamma, -h, -dw);
}

PiezoStage::PiezoStage(const PiezoStageParameters& params) : p_(params) {
  for (std::size_t a = 0; a < 3; ++a) {
    const PiezoAxisParameters& ax = p_.axes[a];
    require_finite(axis_name(a, "travel_min"), ax.travel_min);
    require_finite(axis_name(a, "travel_max"), ax.travel_max);
    if (!(ax.travel_max > ax.travel_min)) {
      throw InvalidParameter(axis_name(a, "travel_max"), ax.travel_max,
                             "must exceed travel_min (a stage needs a non-zero range)");
    }
    require_positive(axis_name(a, "stiffness"), ax.stiffness);
    require_positive(axis_name(a, "resonance"), ax.resonance);
    require_open_interval(axis_name(a, "damping_ratio"), ax.damping_ratio, 0.0, 1.0);
    require_positive(axis_name(a, "max_speed"), ax.max_speed);
    require_non_negative(axis_name(a, "sensor_noise"), ax.sensor_noise);
    require_non_negative(axis_name(a, "sensor_resolution"), ax.sensor_resolution);
    require_finite(axis_name(a, "drift_rate"), ax.drift_rate);
    require_non_negative(axis_name(a, "hysteresis.alpha"), ax.hysteresis.alpha);
    require_non_negative(axis_name(a, "hysteresis.beta"), ax.hysteresis.beta);
    require_finite(axis_name(a, "hysteresis.gamma"), ax.hysteresis.gamma);
    if (std::abs(ax.hysteresis.gamma) > ax.hysteresis.beta) {
      throw InvalidParameter(axis_name(a, "hysteresis.gamma"), ax.hysteresis.gamma,
                             "|gamma| <= beta is needed for a bounded loop");
    }
    require_non_negative(axis_name(a, "creep.gamma"), ax.creep.gamma);
    require_positive(axis_name(a, "creep.t0"), ax.creep.t0);
    if (ax.creep.decades < 1 || ax.creep.decades > kMaxCreepDecades) {
      throw InvalidParameter(axis_name(a, "creep.decades"), static_cast<double>(ax.creep.decades),
                             "must be in 1 .. 10");
    }
    const double omega = 2.0 * kPi * ax.resonance;
    mass_[a] = ax.stiffness / (omega * omega);
    damping_[a] = 2.0 * ax.damping_ratio * std::sqrt(ax.stiffness * mass_[a]);
    for (std::size_t i = 0; i < kMaxCreepDecades; ++i) {
      tau_[a][i] = ax.creep.t0 * std::pow(10.0, static_cast<double>(i) + kCreepDecadeOffset);
    }
  }
  require_positive("stage.velocity_filter", p_.velocity_filter);
  const CoarseStageParameters& c = p_.coarse;
  static constexpr const char* kAxes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const std::string n = std::string("stage.coarse.") + kAxes[a];
    require_finite(n + ".travel_min", c.travel_min[a]);
    require_finite(n + ".travel_max", c.travel_max[a]);
    if (!(c.travel_max[a] > c.travel_min[a])) {
      throw InvalidParameter(n + ".travel_max", c.travel_max[a], "must exceed travel_min");
    }
    require_closed_interval(n + ".position", c.position[a], c.travel_min[a], c.travel_max[a]);
  }
  require_positive("stage.coarse.speed", c.speed);
  sign_ = p_.configuration == StageConfiguration::kSampleMoving ? -1.0 : 1.0;
}

PiezoStageState PiezoStage::make_state(const Vec3& p_fine) const noexcept {
  PiezoStageState s;
  for (std::size_t a = 0; a < 3; ++a) {
    const PiezoAxisParameters& ax = p_.axes[a];
    const double p =
        std::clamp(std::isfinite(p_fine[static_cast<Eigen::Index>(a)]) ? p_fine[static_cast<Eigen::Index>(a)] : 0.0,
                   ax.travel_min, ax.travel_max);
    PiezoAxisState& st = s.axes[a];
    // At rest at q with a fresh loop (h = 0) and settled creep: every
    // element at gamma e0, so q = e0 (1 + decades gamma) and nothing creeps.
    st.q = sign_ * p;
    const double settled = ax.creep.gamma * static_cast<double>(ax.creep.decades);
    st.w = st.q / (1.0 + settled);
    st.h = 0.0;
    for (std::size_t i = 0; i < ax.creep.decades; ++i) st.creep[i] = ax.creep.gamma * st.w;
    st.sensed = p;
  }
  s.coarse = p_.coarse.position;
  s.coarse_target = p_.coarse.position;
  return s;
}

void PiezoStage::discretise(PiezoStageState& s, double h) const noexcept {
  for (std::size_t a = 0; a < 3; ++a) {
    const PiezoAxisParameters& ax = p_.axes[a];
    const double omega = 2.0 * kPi * ax.resonance;
    const double sigma = ax.damping_ratio * omega;
    const double omega_d = omega * std::sqrt(1.0 - ax.damping_ratio * ax.damping_ratio);
    const double e = std::exp(-sigma * h), c = std::cos(omega_d * h), sn = std::sin(omega_d * h);
    s.phi[a] = {e * (c + sigma / omega_d * sn), e * sn / omega_d, -e * omega * omega / omega_d * sn,
                e * (c - sigma / omega_d * sn)};
    for (std::size_t i = 0; i < kMaxCreepDecades; ++i) s.creep_gain[a][i] = -std::expm1(-h / tau_[a][i]);
  }
  s.velocity_alpha = -std::expm1(-2.0 * kPi * p_.velocity_filter * h);
  s.cached_h = h;
}

bool PiezoStage::step(PiezoStageState& s, const Vec3& u_S, double h, Rng& rng) const noexcept {
  if (!(h > 0.0) || !std::isfinite(h)) return false;
  if (h != s.cached_h) discretise(s, h);
  bool clamped = false;
  for (std::size_t a = 0; a < 3; ++a) {
    const PiezoAxisParameters& ax = p_.axes[a];
    PiezoAxisState& st = s.axes[a];
    const auto ia = static_cast<Eigen::Index>(a);
    // Free stroke in stage coordinates, kept inside the stroke of the stack.
    const double q_lo = sign_ > 0.0 ? ax.travel_min : -ax.travel_max;
    const double q_hi = sign_ > 0.0 ? ax.travel_max : -ax.travel_min;
    double w = std::isfinite(u_S[ia]) ? sign_ * u_S[ia] / ax.stiffness : st.w;
    if (w < q_lo || w > q_hi) {
      w = std::clamp(w, q_lo, q_hi);
      clamped = true;
    }
    st.h = bouc_wen_update(ax.hysteresis, st.h, w - st.w);
    st.w = w;
    const double e0 = w - st.h;
    double e = e0;
    if (ax.creep.gamma > 0.0) {
      for (std::size_t i = 0; i < ax.creep.decades; ++i) {
        st.creep[i] += (ax.creep.gamma * e0 - st.creep[i]) * s.creep_gain[a][i];
        e += st.creep[i];
      }
      // The creep acts on the stroke measured from the rest position the
      // state started at; creep alone never pushes the stack beyond its ends.
      e = std::clamp(e, q_lo, q_hi);
    }
    const double y0 = st.q - e, v0 = st.qdot;
    const auto& f = s.phi[a];
    st.q = e + f[0] * y0 + f[1] * v0;
    st.qdot = f[2] * y0 + f[3] * v0;
    // Closed-loop sensor: true p plus noise, quantised.
    double reading = sign_ * st.q;
    if (ax.sensor_noise > 0.0) reading += ax.sensor_noise * rng.normal();
    if (ax.sensor_resolution > 0.0) reading = std::round(reading / ax.sensor_resolution) * ax.sensor_resolution;
    const double rate = s.primed ? (reading - st.sensed) / h : 0.0;
    st.sensed_velocity += s.velocity_alpha * (rate - st.sensed_velocity);
    st.sensed = reading;
    s.drift[ia] += ax.drift_rate * h;
  }
  // Coarse stage: straight towards its target at its speed.
  const Vec3 to_go = s.coarse_target - s.coarse;
  const double dist = to_go.norm(), max_move = p_.coarse.speed * h;
  s.coarse = dist <= max_move ? s.coarse_target : Vec3(s.coarse + to_go * (max_move / dist));
  s.primed = true;
  s.t += h;
  if (clamped) ++s.travel_clamps;
  return clamped;
}

Vec3 PiezoStage::fine_position(const PiezoStageState& s) const noexcept {
  return sign_ * Vec3(s.axes[0].q, s.axes[1].q, s.axes[2].q);
}
Vec3 PiezoStage::fine_velocity(const PiezoStageState& s) const noexcept {
  return sign_ * Vec3(s.axes[0].qdot, s.axes[1].qdot, s.axes[2].qdot);
}
Vec3 PiezoStage::sensed_position(const PiezoStageState& s) const noexcept {
  return Vec3(s.axes[0].sensed, s.axes[1].sensed, s.axes[2].sensed);
}
Vec3 PiezoStage::sensed_velocity(const PiezoStageState& s) const noexcept {
  return Vec3(s.axes[0].sensed_velocity, s.axes[1].sensed_velocity, s.axes[2].sensed_velocity);
}

}  // namespace telenano::slave
