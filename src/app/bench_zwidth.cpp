// `telenano bench zwidth [--device KEY|all] [--json]`: the device's Z-width,
// the stiffest virtual wall the simulated hand on that device renders without
// sustained oscillation (control/zwidth.hpp), at 1 kHz and 10 kHz, without and
// with the passivity controller, beside the Colgate-Schenkel bound 2 (b - |B|)/T.
// Goal (docs/control.md, "Z-width"): k_max at 10 kHz >= 5 x k_max at 1 kHz.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "flag_names.hpp"
#include "telenano/control/zwidth.hpp"
#include "telenano/master/device_specs.hpp"

namespace telenano::app {
namespace {

nlohmann::json zwidth_json(const master::DeviceSpecEntry& e, const control::DeviceZWidth& z) {
  const control::ZWidthParams& m = z.model;
  return {{"device", e.key},
          {"model", e.spec.model},
          {"k_max_1k_N_per_m", z.at_1k.k_max},
          {"k_max_10k_N_per_m", z.at_10k.k_max},
          {"k_max_1k_passivity_N_per_m", z.at_1k_passivity.k_max},
          {"k_max_10k_passivity_N_per_m", z.at_10k_passivity.k_max},
          {"bound_1k_N_per_m", z.at_1k.bound},
          {"bound_10k_N_per_m", z.at_10k.bound},
          {"bound_with_hand_1k_N_per_m", z.at_1k.bound_with_hand},
          {"bound_with_hand_10k_N_per_m", z.at_10k.bound_with_hand},
          {"ratio_10k_1k", z.at_10k.k_max / z.at_1k.k_max},
          {"datasheet_stiffness_N_per_m", e.spec.max_stiffness},
          {"device_mass_kg", m.mass},
          {"device_damping_N_s_per_m", m.damping},
          {"passivity_max_damping_N_s_per_m", m.passivity_max_damping},
          {"hand",
           {{"mass_kg", m.hand.mass}, {"stiffness_N_per_m", m.hand.stiffness}, {"damping_N_s_per_m", m.hand.damping}}},
          {"relative_tolerance", m.relative_tolerance}};
}

void run_bench_zwidth(const std::string& device, bool json) {
  std::vector<const master::DeviceSpecEntry*> entries;
  if (device == "all") {
    for (const auto& e : master::kDeviceSpecs) entries.push_back(&e);
  } else {
    entries.push_back(&with_flag_names(
        {{"device", "--device"}}, [&]() -> const auto& { return master::find_device_spec(device); }));
  }
  nlohmann::json rows = nlohmann::json::array();
  for (const auto* e : entries) rows.push_back(zwidth_json(*e, control::device_zwidth(e->spec)));
  if (json) {
    print_json(device == "all" ? nlohmann::json{{"devices", rows}} : rows[0]);
    return;
  }
  std::string out = fmt::format(
      "Z-width [N/m] (simulated hand {} kg, {} N/m, {} N s/m; bisection to {:.1f} %):\n",
      rows[0]["hand"]["mass_kg"].get<double>(), rows[0]["hand"]["stiffness_N_per_m"].get<double>(),
      rows[0]["hand"]["damping_N_s_per_m"].get<double>(), 100.0 * rows[0]["relative_tolerance"].get<double>());
  out += fmt::format("  {:<10} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>7}\n", "device", "1k", "1k+PC", "bound",
                     "b+hand", "10k", "10k+PC", "bound", "10k/1k");
  for (const auto& r : rows)
    out += fmt::format("  {:<10} {:9.0f} {:9.0f} {:9.0f} {:9.0f} {:9.0f} {:9.0f} {:9.0f} {:7.2f}\n",
                       r["device"].get<std::string>(), r["k_max_1k_N_per_m"].get<double>(),
                       r["k_max_1k_passivity_N_per_m"].get<double>(), r["bound_1k_N_per_m"].get<double>(),
                       r["bound_with_hand_1k_N_per_m"].get<double>(), r["k_max_10k_N_per_m"].get<double>(),
                       r["k_max_10k_passivity_N_per_m"].get<double>(), r["bound_10k_N_per_m"].get<double>(),
                       r["ratio_10k_1k"].get<double>());
  std::cout << out;
}

const RegisterBench kBenchZwidth("zwidth", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand("zwidth", "Stiffest stable virtual wall of a device (Z-width), 1 and 10 kHz");
  struct Opts {
    std::string device = "touch";  // the session's default spec (runtime::StackConfig::device_spec)
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("--device", o->device, "Device spec key (omni, touch, touchx, premium15, falcon) or all")
      ->capture_default_str();
  cmd->add_flag("--json", o->json,
                "Print JSON {device, k_max_1k_N_per_m, k_max_10k_N_per_m, k_max_1k_passivity_N_per_m, "
                "k_max_10k_passivity_N_per_m, bound_1k_N_per_m, ...} (--device all: {devices: [...]})");
  cmd->callback([o] { run_bench_zwidth(o->device, o->json); });
});

}  // namespace
}  // namespace telenano::app
