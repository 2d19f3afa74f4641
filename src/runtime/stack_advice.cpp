#include "telenano/runtime/stack_advice.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "telenano/master/device_specs.hpp"
#include "telenano/physics/cantilever.hpp"
#include "telenano/physics/contact_hertz_dmt_jkr.hpp"
#include "telenano/slave/force_sensor.hpp"

namespace telenano::runtime {

control::TipSide stack_tip_side(const StackConfig& config) {
  const slave::SimulatedAfmParameters& afm = config.afm;
  const physics::Cantilever cantilever(afm.cantilever);
  const slave::ForceSensor sensor(afm.sensor, cantilever);
  // The decoupled Fz estimate of a normal deflection d [m].
  auto force_of = [&](double d) {
    return std::abs(sensor.estimate(d, 0.0, Vec3::UnitZ(), slave::ForceEstimation::kDecoupled).z());
  };
  control::TipSide t;
  t.cantilever_stiffness = cantilever.kz();
  const double full_scale = force_of(afm.sensor.adc_range * afm.sensor.sensitivity);
  double fz_max = afm.protection.max_force;
  if (!(fz_max > 0.0)) fz_max = cantilever.max_normal_force().value_or(full_scale);
  t.max_force = std::min(fz_max, full_scale);
  t.force_resolution = force_of(sensor.lsb() * afm.sensor.sensitivity);
  const physics::MaugisDugdaleParameters& md = afm.interaction.contact;
  const double e_star = physics::reduced_modulus(md.tip, md.sample, "contact.tip", "contact.sample");
  const double pull_off = 2.0 * std::numbers::pi * md.radius * md.work_of_adhesion;  // DMT
  const double a = physics::hertz_radius(t.max_force + pull_off, md.radius, physics::contact_modulus_K(e_star));
  t.contact_stiffness = 2.0 * e_star * a;
  return t;
}

control::ZWidth stack_zwidth(const StackConfig& config) {
  const master::DeviceSpec& spec = master::find_device_spec(config.device_spec).spec;
  return control::zwidth(control::zwidth_params(spec, config.session.rate_hz, config.passivity, config.hand));
}

control::ScalingAdvice stack_scaling_advice(const StackConfig& config, double k_max) {
  control::ScalingAdviceInput in;
  in.position_scale = config.position_scale;
  in.force_scale = config.force_scale;
  in.tip = stack_tip_side(config);
  in.k_max = k_max;
  in.device_peak_force = master::find_device_spec(config.device_spec).spec.max_force;
  return control::advise_scaling(in);
}

const control::ZWidth& ZWidthCache::get(const StackConfig& c) {
  for (const Entry& e : entries_)
    if (e.device_spec == c.device_spec && e.rate_hz == c.session.rate_hz && e.passivity == c.passivity &&
        e.hand.mass == c.hand.mass && e.hand.stiffness == c.hand.stiffness && e.hand.damping == c.hand.damping)
      return e.zwidth;
  entries_.push_back({c.device_spec, c.session.rate_hz, c.passivity, c.hand, stack_zwidth(c)});
  return entries_.back().zwidth;
}

}  // namespace telenano::runtime
