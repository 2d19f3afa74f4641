#include "telenano/control/zwidth.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::control {
namespace {

constexpr double kLowestWall = 1.0;   // bisection range [N/m]
constexpr double kHighestWall = 1e8;  // [N/m]
constexpr int kRk4Steps = 64;         // RK4 steps per sample for the one-sample map [-]
constexpr long kMaxWallSamples = 20'000'000;

// The plant between two samples, x' = v, m v' = u - k_h x - c v with the
// input u (wall force + push) held: s(k+1) = phi s(k) + gamma u.
struct SampleMap {
  std::array<double, 4> phi{};    // row-major 2x2
  std::array<double, 2> gamma{};  // response to u = 1 N from rest
};

SampleMap sample_map(double mass, double spring, double damper, double T) {
  auto rk4 = [&](double x, double v, double u) {
    const double h = T / kRk4Steps;
    auto acc = [&](double xx, double vv) { return (u - spring * xx - damper * vv) / mass; };
    for (int i = 0; i < kRk4Steps; ++i) {
      const double k1x = v, k1v = acc(x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
      x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    return std::array<double, 2>{x, v};
  };
  SampleMap m;
  const auto cx = rk4(1.0, 0.0, 0.0), cv = rk4(0.0, 1.0, 0.0), cu = rk4(0.0, 0.0, 1.0);
  m.phi = {cx[0], cv[0], cx[1], cv[1]};
  m.gamma = {cu[0], cu[1]};
  return m;
}

}  // namespace

void validate(const ZWidthParams& p) {
  require_positive("rate_hz", p.rate_hz);
  require_non_negative("mass", p.mass);
  require_non_negative("damping", p.damping);
  require_positive("hand.mass", p.hand.mass);
  require_non_negative("hand.stiffness", p.hand.stiffness);
  require_non_negative("hand.damping", p.hand.damping);
  require_non_negative("virtual_damping", p.virtual_damping);
  require_non_negative("passivity_max_damping", p.passivity_max_damping);
  require_non_negative("push_force", p.push_force);
  require_positive("impact_speed", p.impact_speed);
  if (p.periods < 8) throw InvalidParameter("periods", p.periods, "must be at least 8");
  require_positive("relative_tolerance", p.relative_tolerance);
}

double device_damping(const master::DeviceSpec& spec) noexcept {
  return spec.servo_rate > 0.0 ? spec.max_stiffness / (2.0 * spec.servo_rate) : 0.0;
}

ZWidthParams zwidth_params(const master::DeviceSpec& spec, double rate_hz, bool passivity,
                           const master::HandParams& hand) {
  ZWidthParams p;
  p.rate_hz = rate_hz;
  p.mass = spec.apparent_mass;
  p.damping = device_damping(spec);
  p.hand = hand;
  p.passivity = passivity;
  p.passivity_max_damping = spec.max_damping;
  validate(p);
  return p;
}

double passivity_bound(double damping, double virtual_damping, double rate_hz) {
  require_positive("rate_hz", rate_hz);
  return std::max(0.0, 2.0 * (damping - std::abs(virtual_damping)) * rate_hz);
}

WallRun run_wall(const ZWidthParams& p, double stiffness) {
  validate(p);
  require_positive("stiffness", stiffness);
  const double T = 1.0 / p.rate_hz;
  const double mass = p.mass + p.hand.mass;
  const double spring = p.hand.stiffness;
  const SampleMap map = sample_map(mass, spring, p.damping + p.hand.damping, T);
  const double period = 2.0 * std::numbers::pi * std::sqrt(mass / (stiffness + spring));
  const long samples = std::clamp(static_cast<long>(std::ceil(p.periods * period / T)), 16L, kMaxWallSamples);
  const long tail_start = samples - samples / 4;
  const double x_eq = p.push_force / (stiffness + spring);

  PassivityParams pc_params;
  pc_params.enabled = p.passivity;
  pc_params.max_damping = p.passivity_max_damping;
  PassivityController pc;
  constexpr double kNoSaturation = std::numeric_limits<double>::infinity();  // the linear Z-width

  WallRun run;
  run.samples = samples;
  double x = 0.0, v = p.impact_speed, x_prev = -p.impact_speed * T;
  for (long k = 0; k < samples; ++k) {
    const double dx = x - x_eq;
    const double energy = 0.5 * mass * v * v + 0.5 * (stiffness + spring) * dx * dx;
    run.peak_energy = std::max(run.peak_energy, energy);
    if (k >= tail_start) run.tail_energy = std::max(run.tail_energy, energy);
    double f = x > 0.0 ? -stiffness * x - p.virtual_damping * (x - x_prev) / T : 0.0;
    f = pc.apply(pc_params, Vec3(f, 0.0, 0.0), Vec3(v, 0.0, 0.0), T, kNoSaturation).x();
    const double u = f + p.push_force;
    const double x_next = map.phi[0] * x + map.phi[1] * v + map.gamma[0] * u;
    const double v_next = map.phi[2] * x + map.phi[3] * v + map.gamma[1] * u;
    x_prev = x;
    x = x_next;
    v = v_next;
    if (!std::isfinite(x) || !std::isfinite(v)) {  // diverged past double range: plainly sustained
      run.tail_energy = run.peak_energy = std::numeric_limits<double>::max();
      break;
    }
  }
  run.port_energy = pc.energy();
  run.dissipated = pc.dissipated();
  return run;
}

ZWidth zwidth(const ZWidthParams& p) {
  validate(p);
  ZWidth z;
  z.bound = passivity_bound(p.damping, p.virtual_damping, p.rate_hz);
  z.bound_with_hand = passivity_bound(p.damping + p.hand.damping, p.virtual_damping, p.rate_hz);
  auto oscillates = [&](double k) {
    ++z.runs;
    return run_wall(p, k).sustained();
  };
  double lo = kLowestWall, hi = kHighestWall;
  if (oscillates(lo)) {
    z.k_unstable = lo;
    return z;
  }
  if (!oscillates(hi)) {
    z.k_max = z.k_unstable = hi;
    return z;
  }
  while (hi / lo >= 1.0 + p.relative_tolerance) {
    const double mid = std::sqrt(lo * hi);
    (oscillates(mid) ? hi : lo) = mid;
  }
  z.k_max = lo;
  z.k_unstable = hi;
  return z;
}

DeviceZWidth device_zwidth(const master::DeviceSpec& spec, const master::HandParams& hand) {
  DeviceZWidth d;
  d.model = zwidth_params(spec, 1000.0, false, hand);
  d.at_1k = zwidth(d.model);
  d.at_10k = zwidth(zwidth_params(spec, 10000.0, false, hand));
  d.at_1k_passivity = zwidth(zwidth_params(spec, 1000.0, true, hand));
  d.at_10k_passivity = zwidth(zwidth_params(spec, 10000.0, true, hand));
  return d;
}

}  // namespace telenano::control
