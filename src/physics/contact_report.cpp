#include "telenano/physics/contact_report.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"

namespace telenano::physics {

nlohmann::json md_report(const MaugisDugdaleContact& model) {
  return {{"lambda", model.lambda()},
          {"reduced_modulus", model.reduced_modulus()},
          {"sigma0", model.sigma0()},
          {"h0", model.h0()},
          {"pull_off_force", model.pull_off_force()},
          {"jump_in_separation", model.jump_in_separation()},
          {"jump_off_separation", model.jump_off_separation()},
          {"force_unit", model.units().force},
          {"radius_unit", model.units().radius},
          {"displacement_unit", model.units().displacement}};
}

nlohmann::json curve_report(const ForceCurveSummary& s, std::size_t samples) {
  return {{"samples", samples},
          {"pull_off_force", s.pull_off_force},
          {"max_repulsive_force", s.max_repulsive_force},
          {"jump_in_separation", s.jump_in_separation},
          {"jump_off_separation", s.jump_off_separation},
          {"hysteresis_energy", s.hysteresis_energy}};
}

nlohmann::json md_points_report(const MdCharacteristicPoints& c) {
  return {{"P_c", c.P_c},     {"A_c", c.A_c},           {"delta_off", c.delta_off},
          {"P_off", c.P_off}, {"delta_in", c.delta_in}, {"P_in", c.P_in}};
}

AdhesionFit fit_adhesion(double radius, const ElasticBody& tip, const ElasticBody& sample, double pull_off_force,
                         double jump_in_separation) {
  if (!std::isfinite(pull_off_force) || pull_off_force >= 0.0)
    throw InvalidParameter("pull_off_force", pull_off_force, "must be a finite force < 0 [N] (tensile)");
  if (!std::isfinite(jump_in_separation) || jump_in_separation <= 0.0)
    throw InvalidParameter("jump_in_separation", jump_in_separation, "must be a finite separation > 0 [m]");
  AdhesionFit fit;
  // h0 = w / sigma0 and sigma0 = 16 w / (9 sqrt(3) z0): h0 = 9 sqrt(3) z0 / 16.
  fit.z0 = 16.0 * jump_in_separation / (9.0 * std::sqrt(3.0));
  auto model = [&](double w) {
    MaugisDugdaleParameters p;
    p.radius = radius;
    p.tip = tip;
    p.sample = sample;
    p.work_of_adhesion = w;
    p.z0 = fit.z0;
    ++fit.iterations;
    return MaugisDugdaleContact(p);
  };
  // |P_c| = (1.5 .. 2) pi w R: a bracket of w a factor 2 wide around the guess.
  const double target = -pull_off_force;
  double lo = target / (2.0 * kPi * radius);
  double hi = target / (1.5 * kPi * radius);
  const double w_min = 1e-6, w_max = 1e3;
  if (!(std::isfinite(lo) && std::isfinite(hi)) || hi < w_min || lo > w_max)
    throw InvalidParameter("pull_off_force", pull_off_force, "is not reached by any w in [1e-6, 1e3] J/m^2");
  lo = std::max(lo / 1.1, w_min);
  hi = std::min(hi * 1.1, w_max);
  // -pull_off_force(w) - target: < 0 at lo, > 0 at hi.
  auto excess = [&](double w) { return -model(w).pull_off_force() - target; };
  while (excess(lo) > 0.0 && lo > w_min) lo = std::max(lo / 2.0, w_min);
  while (excess(hi) < 0.0 && hi < w_max) hi = std::min(hi * 2.0, w_max);
  for (int i = 0; i < 200 && hi / lo - 1.0 > 1e-12; ++i) {
    const double mid = std::sqrt(lo * hi);
    if (excess(mid) < 0.0)
      lo = mid;
    else
      hi = mid;
  }
  fit.work_of_adhesion = std::sqrt(lo * hi);
  const MaugisDugdaleContact m = model(fit.work_of_adhesion);
  if (std::abs(m.pull_off_force() - pull_off_force) > 1e-6 * std::abs(pull_off_force))
    throw InvalidParameter("pull_off_force", pull_off_force, "is not reached by any w in [1e-6, 1e3] J/m^2");
  fit.lambda = m.lambda();
  fit.pull_off_force = m.pull_off_force();
  fit.jump_in_separation = m.jump_in_separation();
  return fit;
}

}  // namespace telenano::physics
