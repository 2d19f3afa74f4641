#include "telenano/slave/force_sensor.hpp"

#include <algorithm>
#include <cmath>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::slave {

double lateral_sensitivity_from_normal(double normal_sensitivity, const physics::Cantilever& cantilever) noexcept {
  return normal_sensitivity * cantilever.slope_per_deflection() / cantilever.twist_per_lateral_displacement();
}

ForceSensor::ForceSensor(const BridgeParameters& params, const physics::Cantilever& cantilever,
                         const CantileverModeParameters& modes)
    : p_(params) {
  require_positive("sensor.sensitivity", p_.sensitivity);
  if (p_.lateral_sensitivity) require_positive("sensor.lateral_sensitivity", *p_.lateral_sensitivity);
  require_non_negative("sensor.electronic_noise", p_.electronic_noise);
  require_positive("sensor.adc_range", p_.adc_range);
  if (p_.adc_bits < 1 || p_.adc_bits > 31) {
    throw InvalidParameter("sensor.adc_bits", static_cast<double>(p_.adc_bits), "must be in 1 .. 31");
  }
  require_non_negative("sensor.temperature", p_.temperature);
  require_positive("cantilever_mode.q", modes.q);
  quality_factor_ = modes.q;
  flexural_f0_ = modes.f0.value_or(cantilever.resonance_frequency().value_or(0.0));
  torsional_f0_ = cantilever.torsional_resonance_frequency().value_or(0.0);
  dfx_ = cantilever.dtheta_per_fx();
  dfz_ = cantilever.dtheta_per_fz();
  lateral_compliance_ = 1.0 / cantilever.k_phi() + 1.0 / cantilever.ky();
  torsion_fraction_ = cantilever.torsion_fraction();
  k_phi_ = cantilever.k_phi();
  lateral_sensitivity_ = p_.lateral_sensitivity.value_or(lateral_sensitivity_from_normal(p_.sensitivity, cantilever));
  // Equipartition: <d^2> = kB T / k for the bending mode (k = kz) and for the
  // torsion mode that the lateral channel sees (<y_phi^2> = kB T / k_phi).
  thermal_rms_ = cantilever.thermal_noise(p_.temperature);
  lateral_thermal_rms_ = std::sqrt(kBoltzmann * p_.temperature / k_phi_);
  lsb_ = 2.0 * p_.adc_range / std::ldexp(1.0, p_.adc_bits);
}

double ForceSensor::quantise(double v, bool& saturated) const noexcept {
  if (!(v > -p_.adc_range)) {
    saturated = true;
    return -p_.adc_range;
  }
  const double top = p_.adc_range - lsb_;
  if (v > top) {
    saturated = true;
    return top;
  }
  return std::round(v / lsb_) * lsb_;
}

namespace {
double band_fraction(double bandwidth, double f0, double q) noexcept {
  if (!(f0 > 0.0) || !(bandwidth < std::numeric_limits<double>::infinity())) return 1.0;
  return std::clamp(2.0 * bandwidth / (kPi * f0 * q), 0.0, 1.0);
}
}  // namespace

double ForceSensor::thermal_band_fraction(double bandwidth) const noexcept {
  return band_fraction(bandwidth, flexural_f0_, quality_factor_);
}

double ForceSensor::lateral_thermal_band_fraction(double bandwidth) const noexcept {
  return band_fraction(bandwidth, torsional_f0_, quality_factor_);
}

BridgeReading ForceSensor::measure(double deflection, double lateral_deflection, Rng& rng,
                                   double bandwidth) const noexcept {
  BridgeReading r;
  double d = deflection, dy = torsion_fraction_ * lateral_deflection;
  if (thermal_rms_ > 0.0) {
    d += thermal_rms_ * std::sqrt(thermal_band_fraction(bandwidth)) * rng.normal();
    dy += lateral_thermal_rms_ * std::sqrt(lateral_thermal_band_fraction(bandwidth)) * rng.normal();
  }
  double v = d / p_.sensitivity, vy = dy / lateral_sensitivity_;
  if (p_.electronic_noise > 0.0) {
    v += p_.electronic_noise * rng.normal();
    vy += p_.electronic_noise * rng.normal();
  }
  r.voltage = quantise(v, r.saturated);
  r.lateral_voltage = quantise(vy, r.saturated);
  r.deflection = r.voltage * p_.sensitivity;
  r.lateral_deflection = r.lateral_voltage * lateral_sensitivity_ / torsion_fraction_;
  return r;
}

Vec3 ForceSensor::estimate(double deflection, double lateral_deflection, const Vec3& n_S,
                           ForceEstimation mode) const noexcept {
  const double fy = lateral_deflection / lateral_compliance_;
  if (mode == ForceEstimation::kSurfaceNormal && std::isfinite(n_S.x()) && std::isfinite(n_S.z())) {
    const double nxz = std::hypot(n_S.x(), n_S.z());
    if (nxz > 1e-6) {
      const double nx = n_S.x() / nxz, nz = n_S.z() / nxz;
      const double den = dfx_ * nx + dfz_ * nz;
      // A normal almost along the beam's insensitive direction gives no split.
      if (std::abs(den) > 0.1 * std::abs(dfz_)) {
        const double f = deflection / den;
        return Vec3(f * nx, fy, f * nz);
      }
    }
  }
  return Vec3(0.0, fy, deflection / dfz_);
}

Vec3 ForceSensor::force_noise(double bandwidth) const noexcept {
  const double noise = p_.electronic_noise;
  // Normal channel, in metres of d_theta: thermal, electronic, ADC step.
  const double s_n = p_.sensitivity;
  const double d_var = thermal_rms_ * thermal_rms_ * thermal_band_fraction(bandwidth) + (noise * s_n) * (noise * s_n) +
                       (lsb_ * s_n) * (lsb_ * s_n) / 12.0;
  const double normal = std::sqrt(d_var) / std::abs(dfz_);
  // Lateral channel, in volts: the twist's thermal term through s_lat, electronic, ADC step.
  const double thermal_v =
      lateral_thermal_rms_ * std::sqrt(lateral_thermal_band_fraction(bandwidth)) / lateral_sensitivity_;
  const double v_var = thermal_v * thermal_v + noise * noise + lsb_ * lsb_ / 12.0;
  const double lateral = lateral_force_per_volt() * std::sqrt(v_var);
  return Vec3(normal, lateral, normal);
}

}  // namespace telenano::slave
