#include "telenano/control/pd_controller.hpp"

#include <algorithm>
#include <string>

#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"

namespace telenano::control {

PdGains PdGains::for_stage(double mass, double stage_stiffness, double stage_damping, double bandwidth, double zeta,
                           bool compensate_flexure) {
  require_positive("mass", mass);
  require_non_negative("stage_stiffness", stage_stiffness);
  require_non_negative("stage_damping", stage_damping);
  require_positive("bandwidth", bandwidth);
  require_non_negative("zeta", zeta);
  // With feedforward Kff = k the flexure still stiffens the error dynamics,
  // so Kp = m w^2 - k either way.
  const double kp = std::max(0.0, mass * bandwidth * bandwidth - stage_stiffness);
  const double kv = std::max(0.0, 2.0 * zeta * mass * bandwidth - stage_damping);
  PdGains g;
  g.kp = Vec3::Constant(kp);
  g.kv = Vec3::Constant(kv);
  g.kff = Vec3::Constant(compensate_flexure ? stage_stiffness : 0.0);
  return g;
}

void validate(const PdGains& g) {
  require_non_negative("kp", g.kp);
  require_non_negative("kv", g.kv);
  require_non_negative("kff", g.kff);
}

}  // namespace telenano::control
