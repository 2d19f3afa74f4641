// `telenano contact md ...`: the exact Maugis-Dugdale solution, either
// nondimensional (Johnson-Greenwood units, --lambda) or for a real tip-sample
// pair in SI (--radius, --youngs-modulus, ...).
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include "flag_names.hpp"
#include "force_curve_csv.hpp"
#include "telenano/core/error.hpp"
#include "telenano/physics/contact_report.hpp"
#include "telenano/physics/force_curve.hpp"
#include "telenano/physics/maugis_dugdale.hpp"

namespace telenano::app {
namespace {

struct MdOptions {
  std::optional<double> lambda, load, delta;
  std::string branch = "retract";
  bool pull_off = false;
  // SI mode
  std::optional<double> radius, youngs, poisson, sample_youngs, sample_poisson, work, z0, sigma0;
  bool sweep = false;
  std::string out;
  double from = 2e-9, to = -1e-9;
  std::size_t points = 2001;
  bool json = false;
};

void run_nondimensional(const MdOptions& o) {
  const int modes = (o.load ? 1 : 0) + (o.delta ? 1 : 0) + (o.pull_off ? 1 : 0);
  if (modes != 1) throw Error("contact md --lambda: give exactly one of --load, --delta, --pull-off");
  std::optional<physics::MaugisDugdale> md;
  with_flag_names({{"lambda", "--lambda"}}, [&] { md.emplace(*o.lambda); });
  nlohmann::json j;
  if (o.load) {
    physics::MdBranchPoint p;
    with_flag_names({{"load", "--load"}}, [&] { p = md->solve_load(*o.load); });
    j = {{"A", p.A}, {"delta", p.delta}, {"m", p.m}};
  } else if (o.delta) {
    if (!std::isfinite(*o.delta)) throw InvalidParameter("--delta", *o.delta, "must be a finite number");
    if (o.branch != "retract" && o.branch != "approach")
      throw InvalidParameter("--branch", o.branch, "must be 'retract' or 'approach'");
    // Retract starts attached (coming from contact), approach starts free.
    physics::MdContactState state;
    state.attached = o.branch == "retract";
    const auto p = md->force(*o.delta, state);
    if (state.clamped_inputs) throw InvalidParameter("--delta", *o.delta, "is beyond the model's range");
    j = {{"P", p.P}, {"A", p.A}, {"state", p.attached ? "attached" : "free"}};
  } else {
    j = physics::md_points_report(md->points());
  }
  if (o.json) {
    print_json(j);
    return;
  }
  for (auto it = j.begin(); it != j.end(); ++it) std::cout << it.key() << " = " << it.value() << '\n';
}

physics::MaugisDugdaleParameters si_parameters(const MdOptions& o) {
  auto need = [](const std::optional<double>& v, const char* flag) {
    if (!v) throw InvalidParameter(flag, "(missing)", "is required without --lambda");
    return *v;
  };
  physics::MaugisDugdaleParameters p;
  p.radius = need(o.radius, "--radius");
  p.tip = {need(o.youngs, "--youngs-modulus"), need(o.poisson, "--poisson")};
  p.sample = {o.sample_youngs.value_or(p.tip.youngs_modulus), o.sample_poisson.value_or(p.tip.poisson)};
  p.work_of_adhesion = need(o.work, "--work-of-adhesion");
  if (o.z0.has_value() == o.sigma0.has_value())
    throw InvalidParameter("--z0", "", "give exactly one of --z0 and --sigma0");
  if (o.z0) p.z0 = *o.z0;
  if (o.sigma0) p.sigma0 = *o.sigma0;
  return p;
}

void run_dimensional(const MdOptions& o) {
  if (o.load || o.delta || o.pull_off)
    throw Error("contact md: --load, --delta and --pull-off are nondimensional and need --lambda");
  const auto params = si_parameters(o);
  std::optional<physics::MaugisDugdaleContact> model;
  with_flag_names({{"radius", "--radius"},
                   {"tip.E", "--youngs-modulus"},
                   {"tip.nu", "--poisson"},
                   {"sample.E", "--sample-youngs-modulus"},
                   {"sample.nu", "--sample-poisson"},
                   {"work_of_adhesion", "--work-of-adhesion"},
                   {"z0", "--z0"},
                   {"sigma0", "--sigma0"},
                   {"lambda", "--radius (gives lambda)"}},
                  [&] { model.emplace(params); });
  nlohmann::json j = physics::md_report(*model);
  if (o.sweep) {
    if (o.out.empty()) throw InvalidParameter("--out", "", "--sweep needs --out FILE.csv");
    std::vector<physics::ForceCurveSample> curve;
    with_flag_names({{"start", "--from"}, {"end", "--to"}, {"points", "--points"}},
                    [&] { curve = physics::approach_retract(*model, o.from, o.to, o.points); });
    write_force_curve_csv(o.out, curve);
    const auto s = physics::summarize(curve);
    j["curve"] = physics::curve_report(s, curve.size());
    j["curve"]["file"] = o.out;
  }
  if (o.json) {
    print_json(j);
    return;
  }
  std::cout << fmt::format(
      "Maugis-Dugdale: lambda = {:.4g}, E* = {:.4g} Pa, sigma0 = {:.4g} Pa, h0 = {:.4g} m\n"
      "  pull-off force (load control) {:.4g} N\n  jump-in at {:.4g} m, jump-off at {:.4g} m\n",
      model->lambda(), model->reduced_modulus(), model->sigma0(), model->h0(), model->pull_off_force(),
      model->jump_in_separation(), model->jump_off_separation());
  if (o.sweep) std::cout << "  curve written to " << o.out << '\n';
}

const RegisterCommand kContact("contact", [](CLI::App& parent) {
  auto* contact = parent.add_subcommand("contact", "Tip-sample contact mechanics");
  contact->require_subcommand(1, 1);
  auto o = std::make_shared<MdOptions>();
  auto* md = contact->add_subcommand(
      "md", "Exact Maugis-Dugdale: nondimensional with --lambda (Johnson-Greenwood units), or SI with --radius ...");
  md->add_option("--lambda", o->lambda, "Maugis transition parameter lambda [-] (> 0)");
  md->add_option("--load", o->load, "Load-controlled: load P/(pi w R) [-] -> A, delta, m");
  md->add_option("--delta", o->delta, "Displacement-controlled: indentation delta [-] -> P, A, state");
  md->add_option("--branch", o->branch, "With --delta: 'retract' (start attached) or 'approach' (start free)")
      ->capture_default_str();
  md->add_flag("--pull-off", o->pull_off, "Pull-off (load control) and jump-off (displacement control) points");
  md->add_option("--radius", o->radius, "Tip radius R [m]");
  md->add_option("--youngs-modulus", o->youngs, "Tip Young's modulus [Pa]");
  md->add_option("--poisson", o->poisson, "Tip Poisson ratio [-]");
  md->add_option("--sample-youngs-modulus", o->sample_youngs, "Sample Young's modulus [Pa] (default: the tip's)");
  md->add_option("--sample-poisson", o->sample_poisson, "Sample Poisson ratio [-] (default: the tip's)");
  md->add_option("--work-of-adhesion", o->work, "Work of adhesion w [J/m^2]");
  md->add_option("--z0", o->z0, "Lennard-Jones equilibrium distance [m] (sigma0 = 16 w/(9 sqrt3 z0))");
  md->add_option("--sigma0", o->sigma0, "Dugdale stress [Pa]");
  md->add_flag("--sweep", o->sweep, "Write an approach-retract force-separation curve (needs --out)");
  md->add_option("--out", o->out, "CSV file for --sweep");
  md->add_option("--from", o->from, "Sweep start separation [m]")->capture_default_str();
  md->add_option("--to", o->to, "Sweep end separation [m] (negative: indentation)")->capture_default_str();
  md->add_option("--points", o->points, "Samples per leg")->capture_default_str();
  md->add_flag("--json", o->json, "Print JSON");
  md->callback([o] {
    if (o->lambda)
      run_nondimensional(*o);
    else
      run_dimensional(*o);
  });
});

}  // namespace
}  // namespace telenano::app
