// `telenano advise [--alpha-p A] [--alpha-f A] [--kz K] [--device KEY]
// [--config FILE] [--json]`: whether the scales fit the haptic device
// (runtime/stack_advice.hpp): the stiffness the hand feels against the
// device's Z-width at the loop rate (with passivity control as the session
// runs it), the largest reflected tip force against the device's peak force,
// and the force resolution at the hand. Values come from the configuration
// (default: the paper's, configs/paper.toml); the flags override it.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "flag_names.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/experiment/config.hpp"
#include "telenano/runtime/stack_advice.hpp"

namespace telenano::app {
namespace {

struct AdviseOptions {
  std::string config;
  std::string device;
  double alpha_p = 0.0, alpha_f = 0.0, kz = 0.0;
  const CLI::Option* alpha_p_opt = nullptr;
  const CLI::Option* alpha_f_opt = nullptr;
  const CLI::Option* kz_opt = nullptr;
  bool json = false;
};

void run_advise(const AdviseOptions& o) {
  runtime::StackConfig c =
      o.config.empty() ? experiment::paper_config().stack : experiment::load_config(o.config).stack;
  if (o.alpha_p_opt->count() > 0) c.position_scale = require_positive("--alpha-p", o.alpha_p);
  if (o.alpha_f_opt->count() > 0) c.force_scale = require_positive("--alpha-f", o.alpha_f);
  if (o.kz_opt->count() > 0) c.afm.cantilever.kz = require_positive("--kz", o.kz);
  if (!o.device.empty()) c.device_spec = o.device;
  const control::ZWidth z = with_flag_names({{"device", "--device"}, {"rate_hz", "[loop] rate_hz"}},
                                            [&] { return runtime::stack_zwidth(c); });
  const control::ScalingAdvice a = with_flag_names({{"alpha_p", "--alpha-p"}, {"alpha_f", "--alpha-f"}, {"kz", "--kz"}},
                                                   [&] { return runtime::stack_scaling_advice(c, z.k_max); });
  const control::TipSide tip = runtime::stack_tip_side(c);
  if (o.json) {
    print_json({{"felt_stiffness_N_per_m", a.felt_stiffness},
                {"k_max_N_per_m", a.k_max},
                {"margin", a.margin},
                {"max_force_N", a.max_force},
                {"force_resolution_N", a.force_resolution},
                {"warnings", a.warnings},
                {"device", c.device_spec},
                {"device_peak_force_N", a.device_peak_force},
                {"rate_hz", c.session.rate_hz},
                {"passivity", c.passivity},
                {"alpha_p", c.position_scale},
                {"alpha_f", c.force_scale},
                {"kz_N_per_m", tip.cantilever_stiffness},
                {"contact_stiffness_N_per_m", tip.contact_stiffness},
                {"tip_stiffness_N_per_m", a.tip_stiffness},
                {"max_tip_force_N", tip.max_force},
                {"tip_force_resolution_N", tip.force_resolution},
                {"source", o.config.empty() ? std::string("built-in paper defaults") : o.config}});
    return;
  }
  std::string out =
      fmt::format("scaling alpha_p {:.3g}, alpha_f {:.3g} on {} at {} Hz (passivity {}):\n", c.position_scale,
                  c.force_scale, c.device_spec, c.session.rate_hz, c.passivity ? "on" : "off");
  out += fmt::format("  felt stiffness   {:10.4g} N/m  (kz {:.4g} N/m in series with the contact's {:.4g} N/m)\n",
                     a.felt_stiffness, tip.cantilever_stiffness, tip.contact_stiffness);
  out += fmt::format("  device Z-width   {:10.4g} N/m  margin {:.3g}\n", a.k_max, a.margin);
  out += fmt::format("  largest force    {:10.4g} N    (tip {:.4g} N; device peak {:.4g} N)\n", a.max_force,
                     tip.max_force, a.device_peak_force);
  out += fmt::format("  force resolution {:10.4g} N    (tip {:.4g} N per ADC step)\n", a.force_resolution,
                     tip.force_resolution);
  for (const auto& w : a.warnings) out += "  warning: " + w + '\n';
  std::cout << out;
}

const RegisterCommand kAdvise("advise", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand("advise", "Check the scales against the haptic device (Z-width, peak force)");
  auto o = std::make_shared<AdviseOptions>();
  o->alpha_p_opt = cmd->add_option("--alpha-p", o->alpha_p, "Position scale alpha_p (default: the config's)");
  o->alpha_f_opt = cmd->add_option("--alpha-f", o->alpha_f, "Force scale alpha_f (default: the config's)");
  o->kz_opt = cmd->add_option("--kz", o->kz, "Cantilever normal stiffness [N/m] (default: the config's)");
  cmd->add_option("--device", o->device, "Device spec key (default: the config's [master] spec, touch)");
  cmd->add_option("--config", o->config, "TOML configuration (default: the paper's values, configs/paper.toml)");
  cmd->add_flag("--json", o->json,
                "Print JSON {felt_stiffness_N_per_m, k_max_N_per_m, margin, max_force_N, force_resolution_N, "
                "warnings, ...}");
  cmd->callback([o] { run_advise(*o); });
});

}  // namespace
}  // namespace telenano::app
