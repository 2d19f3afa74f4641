// `telenano demo [--out DIR] [--surface SPEC]`: headless, the approach-retract
// force curve of the paper's z-direction touch (Fig. 8), first of the contact
// model alone, then through the simulated AFM on the demo surface (the
// synthetic Fig. 5 tips unless a file is given), then the touch-z and
// deform-sequence experiments through the whole pipeline, with their figures
// in DIR (default ./telenano-demo).
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "flag_names.hpp"
#include "force_curve_csv.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "telenano/experiment/approach_retract.hpp"
#include "telenano/experiment/deform_sequence.hpp"
#include "telenano/experiment/touch.hpp"
#include "telenano/surface/load_surface.hpp"

namespace telenano::app {
namespace {

// The contact model alone: prints its summary, writes DIR/force_curve.csv.
void run_model_demo(const std::string& out_dir, std::ostream& out) {
  const experiment::ModelCurveConfig config;
  const experiment::ModelCurve r = experiment::run_model_curve(config);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw FileError(out_dir, ec.message());
  const std::string csv = (std::filesystem::path(out_dir) / "force_curve.csv").string();
  write_force_curve_csv(csv, r.samples);
  const double step = (config.start - config.end) / static_cast<double>(config.points - 1);
  const physics::MaugisDugdaleParameters& c = config.contact;
  out << fmt::format(
      "telenano demo: approach-retract of a {:g} nm tip (E = {:g} GPa, nu = {:g}) on a flat "
      "(E = {:g} GPa, nu = {:g}),\n"
      "  w = {:g} J/m^2, z0 = {:g} nm -> sigma0 = {:.3g} GPa, h0 = {:.3f} nm, lambda = {:.3f} (Maugis-Dugdale)\n"
      "  sweep {:+.2f} nm -> {:+.2f} nm -> {:+.2f} nm, {} samples per leg ({:.1f} pm steps)\n"
      "  jump-in  at separation {:+.3f} nm (model: {:+.3f} nm)\n"
      "  max repulsive force    {:.2f} nN (at {:+.2f} nm)\n"
      "  pull-off force         {:.2f} nN on retract under displacement control\n"
      "                         {:.2f} nN load-controlled pull-off (the force an operator feels)\n"
      "  jump-off at separation {:+.3f} nm (model: {:+.3f} nm)\n"
      "  hysteresis (work lost) {:.3g} aJ\n",
      c.radius * 1e9, c.tip.youngs_modulus * 1e-9, c.tip.poisson, c.sample.youngs_modulus * 1e-9, c.sample.poisson,
      c.work_of_adhesion, c.z0 * 1e9, r.sigma0 * 1e-9, r.h0 * 1e9, r.lambda, config.start * 1e9, config.end * 1e9,
      config.start * 1e9, config.points, step * 1e12, r.summary.jump_in_separation * 1e9, r.model_jump_in * 1e9,
      r.summary.max_repulsive_force * 1e9, config.end * 1e9, r.summary.pull_off_force * 1e9,
      r.model_pull_off_force * 1e9, r.summary.jump_off_separation * 1e9, r.model_jump_off * 1e9,
      r.summary.hysteresis_energy * 1e18);
  out << "  curve written to " << csv << '\n';
}

// The simulated AFM on the highest point of the demo surface.
void run_instrument_demo(const std::string& surface_spec, double max_force, std::ostream& out) {
  const experiment::InstrumentTouch r = with_flag_names({{"max_force", "--max-force"}, {"surface", "--surface"}}, [&] {
    return experiment::run_instrument_touch(surface_spec, max_force);
  });
  out << fmt::format(
      "telenano demo: the simulated AFM (paper Sec. 5 cantilever, kz = {:g} N/m, 34.4 nm/V bridge) on '{}'\n"
      "  ({} x {} px over {:.3g} x {:.3g} um), touching its highest point at ({:.3f}, {:.3f}) um, z = {:.1f} nm\n"
      "  approach and retract at 0.1 um/s, 10 kHz ticks, stage servo, noise and ADC on\n"
      "  jump-in  at undeflected gap {:+.3f} nm\n"
      "  max repulsive force    {:.1f} nN (sensed through the bridge)\n"
      "  pull-off force         {:.1f} nN (sensed)\n"
      "  jump-off at undeflected gap {:+.3f} nm\n",
      r.kz, surface_spec, r.xres, r.yres, r.xreal * 1e6, r.yreal * 1e6, r.apex_x * 1e6, r.apex_y * 1e6, r.apex_z * 1e9,
      r.jump_in_gap * 1e9, r.max_force * 1e9, r.pull_off_force * 1e9, r.jump_off_gap * 1e9);
}

void run_experiments_demo(const std::string& out_dir, const std::string& surface_spec, std::ostream& out) {
  experiment::ExperimentConfig cfg = experiment::paper_config();
  const std::filesystem::path dir = out_dir;
  if (surface_spec != surface::kDefaultSurfaceSpec) cfg.stack.surface = surface_spec;
  const auto z = experiment::run_touch_z(cfg, dir / "touch-z");
  out << fmt::format(
      "The paper's z-direction touch (Fig. 8) through the whole pipeline (scripted operator, bilateral\n"
      "controller, simulated AFM, force back to the hand): pull-off {:.1f} nN, max repulsive {:.1f} nN,\n"
      "jump-in at {:.2f} nm and jump-off at {:.2f} nm (predicted {:.2f} and {:.2f} nm)\n"
      "  figures: {}/touch-z/force.png, trace.csv, summary.json\n",
      1e9 * z.pull_off_N, 1e9 * z.max_repulsive_N, 1e9 * z.jump_in_separation_m, 1e9 * z.jump_off_separation_m,
      1e9 * z.predicted.jump_in_separation, 1e9 * z.predicted.jump_off_separation, dir.string());
  try {
    const auto d = experiment::run_deform_sequence(cfg, {}, dir / "deform-sequence");
    out << fmt::format(
        "The deformation sequence (Fig. 10): far, close, contact, pushing harder (dent {:.1f} nm)\n"
        "  frames: {}/deform-sequence/frame1_far.png ... frame4_harder.png, contact_sheet.png\n",
        1e9 * d.frames[3].dent, dir.string());
  } catch (const Error& e) {
    out << "The deformation sequence needs a headless OpenGL context: " << e.what() << '\n';
  }
}

const RegisterCommand kDemo("demo", [](CLI::App& parent) {
  auto out_dir = std::make_shared<std::string>("telenano-demo");
  auto surface_spec = std::make_shared<std::string>(surface::kDefaultSurfaceSpec);
  auto max_force = std::make_shared<double>(100e-9);
  auto* cmd = parent.add_subcommand(
      "demo", "Headless demo: approach-retract of a Si tip on Si, exact MD, then through the simulated AFM");
  cmd->add_option("--out", *out_dir, "Directory for the curve and the experiments' figures")->capture_default_str();
  cmd->add_option(
      "--surface", *surface_spec,
      "Surface for the instrument part: file path[,key=value...] or synthetic:NAME (default synthetic:tips)");
  cmd->add_option("--max-force", *max_force, "Repulsive force at which the instrument retracts [N] (default 100e-9)");
  cmd->callback([out_dir, surface_spec, max_force] {
    require_positive("--max-force", *max_force);  // before any output
    run_model_demo(*out_dir, std::cout);
    std::cout << '\n';
    run_instrument_demo(*surface_spec, *max_force, std::cout);
    std::cout << '\n';
    run_experiments_demo(*out_dir, *surface_spec, std::cout);
  });
});

}  // namespace
}  // namespace telenano::app
