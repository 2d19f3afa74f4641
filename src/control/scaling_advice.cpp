#include "telenano/control/scaling_advice.hpp"

#include <fmt/format.h>

#include "telenano/core/validate.hpp"

namespace telenano::control {

ScalingAdvice advise_scaling(const ScalingAdviceInput& in) {
  require_positive("alpha_p", in.position_scale);
  require_positive("alpha_f", in.force_scale);
  require_positive("kz", in.tip.cantilever_stiffness);
  require_non_negative("contact_stiffness", in.tip.contact_stiffness);
  require_positive("max_tip_force", in.tip.max_force);
  require_positive("force_resolution", in.tip.force_resolution);
  require_positive("k_max", in.k_max);
  require_positive("device_peak_force", in.device_peak_force);

  ScalingAdvice a;
  const double kz = in.tip.cantilever_stiffness, kc = in.tip.contact_stiffness;
  a.tip_stiffness = kc > 0.0 ? 1.0 / (1.0 / kz + 1.0 / kc) : kz;
  a.felt_stiffness = in.force_scale * in.position_scale * a.tip_stiffness;
  a.k_max = in.k_max;
  a.margin = a.k_max / a.felt_stiffness;
  a.max_force = in.force_scale * in.tip.max_force;
  a.device_peak_force = in.device_peak_force;
  a.force_resolution = in.force_scale * in.tip.force_resolution;
  a.stiffness_exceeded = a.felt_stiffness > a.k_max;
  a.force_exceeded = a.max_force > a.device_peak_force;
  if (a.stiffness_exceeded)
    a.warnings.push_back(
        fmt::format("felt stiffness {:.4g} N/m is above the device's Z-width {:.4g} N/m: the contact will oscillate "
                    "(lower alpha_f or alpha_p by {:.2g}x)",
                    a.felt_stiffness, a.k_max, 1.0 / a.margin));
  if (a.force_exceeded)
    a.warnings.push_back(
        fmt::format("the largest tip force reflects as {:.4g} N, above the device's peak force {:.4g} N: forces beyond "
                    "{:.4g} N at the tip are clipped at the hand",
                    a.max_force, a.device_peak_force, a.device_peak_force / in.force_scale));
  return a;
}

}  // namespace telenano::control
