// `telenano experiment NAME [--config FILE] --out DIR [--json]`: the paper's
// experiments (Sec. 5) end to end, with a progress bar on the terminal.
// NAME: touch-z (Fig. 8) and touch-xy (Fig. 9) write trace.csv, summary.json,
// force.png, session.tnrec; deform-sequence (Fig. 10) four frames and a contact
// sheet; loop-times (Table 1) table.md and summary.json; push-particle
// (docs/objects.md) trace.csv, summary.json, force.png, before.png, after.png, session.tnrec;
// drift (docs/imaging.md) trace.csv, summary.json, drift.png.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "telenano/core/error.hpp"
#include "telenano/experiment/config.hpp"
#include "telenano/experiment/deform_sequence.hpp"
#include "telenano/experiment/drift.hpp"
#include "telenano/experiment/loop_times.hpp"
#include "telenano/experiment/push_particle.hpp"
#include "telenano/experiment/push_rod.hpp"
#include "telenano/experiment/touch.hpp"
#if defined(TELENANO_HAVE_VIEWER)
#include "telenano/viewer/headless_context.hpp"
#include "telenano/viewer/render_bench.hpp"
#endif

namespace telenano::app {
namespace {

struct ExperimentOptions {
  std::string name;
  std::string config;
  std::string out;
  bool json = false;
};

// A one-line bar on stderr when it is a terminal; nothing otherwise (logs stay clean).
experiment::Progress progress_bar(const std::string& name) {
  if (isatty(STDERR_FILENO) == 0) return {};
  return [name, last = -1](double f) mutable {
    const int pct = static_cast<int>(100.0 * f);
    if (pct == last) return;
    last = pct;
    const int filled = pct / 4;
    std::fprintf(stderr, "\r%-10s [%.*s%*s] %3d%%", name.c_str(), filled, "#########################", 25 - filled, "",
                 pct);
    if (pct >= 100) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

// The viewer's frame timer when the viewer is built (graphics row of loop-times):
// 3-D frames of a 200 x 200 scan deforming under the tip, headless.
experiment::FrameTimer graphics_frame_timer(const experiment::ExperimentConfig& cfg) {
  (void)cfg;
#if defined(TELENANO_HAVE_VIEWER)
  std::shared_ptr<viewer::HeadlessContext> context;
  try {
    context = std::make_shared<viewer::HeadlessContext>();
  } catch (const Error& e) {
    std::cerr << "telenano: warning: no graphics row: " << e.what() << '\n';
    return {};
  }
  return [context](std::size_t frames) { return viewer::time_graphics_frames(frames); };
#else
  return {};
#endif
}

// What the hand felt in a touch, as both touches' --json gives it (summary.json has the same keys).
nlohmann::json hand_keys(const experiment::HandMetrics& m) {
  return {{"hand_jitter_N", m.jitter_N}, {"hand_peak_N", m.peak_N}, {"free_rms_N", m.free_rms_N}};
}

void run_experiment(const ExperimentOptions& o) {
  // The pushing experiments and drift start from their own defaults
  // (configs/push-particle.toml, push-rod.toml, drift.toml).
  const bool pushing = o.name == "push-particle" || o.name == "push-rod";
  const experiment::ExperimentConfig base = o.name == "push-rod" ? experiment::push_rod_config()
                                            : o.name == "drift"  ? experiment::drift_config()
                                            : pushing            ? experiment::push_config()
                                                                 : experiment::paper_config();
  const experiment::ExperimentConfig cfg = o.config.empty() ? base : experiment::load_config(o.config, base);
  const std::filesystem::path out = o.out;
  nlohmann::json doc;
  if (o.name == "touch-z") {
    const auto r = experiment::run_touch_z(cfg, out, progress_bar(o.name));
    doc = {{"pull_off_N", r.pull_off_N},
           {"max_repulsive_N", r.max_repulsive_N},
           {"jump_in_separation_m", r.jump_in_separation_m},
           {"jump_off_separation_m", r.jump_off_separation_m},
           {"predicted_jump_in_separation_m", r.predicted.jump_in_separation},
           {"predicted_jump_off_separation_m", r.predicted.jump_off_separation}};
    doc.update(hand_keys(r.hand));
    if (!o.json)
      std::cout << fmt::format(
          "touch-z: pull-off {:.1f} nN, max repulsive {:.1f} nN, jump-in at {:.3f} nm (predicted {:.3f}), "
          "jump-off at {:.3f} nm (predicted {:.3f})\n",
          1e9 * r.pull_off_N, 1e9 * r.max_repulsive_N, 1e9 * r.jump_in_separation_m,
          1e9 * r.predicted.jump_in_separation, 1e9 * r.jump_off_separation_m, 1e9 * r.predicted.jump_off_separation);
  } else if (o.name == "touch-xy") {
    const auto r = experiment::run_touch_xy(cfg, out, progress_bar(o.name));
    doc = {{"fx_min_N", r.fx_min_N},
           {"fx_max_N", r.fx_max_N},
           {"fy_min_N", r.fy_min_N},
           {"fy_max_N", r.fy_max_N},
           {"contact_ticks", r.contact_ticks}};
    doc.update(hand_keys(r.hand));
    if (!o.json)
      std::cout << fmt::format(
          "touch-xy: Fx from {:.1f} to {:.1f} nN, Fy from {:.1f} to {:.1f} nN, {} ticks in contact\n", 1e9 * r.fx_min_N,
          1e9 * r.fx_max_N, 1e9 * r.fy_min_N, 1e9 * r.fy_max_N, r.contact_ticks);
  } else if (o.name == "push-particle") {
    const auto r = experiment::run_push_particle(cfg, out, progress_bar(o.name));
    doc = {{"critical_force_N", r.critical_force_N},
           {"predicted_critical_force_N", r.predicted_critical_force_N},
           {"mode", r.mode},
           {"push_distance_m", r.push_distance_m},
           {"distance_m", r.distance_m},
           {"lateral_deviation_m", r.lateral_deviation_m}};
    if (!o.json)
      std::cout << fmt::format(
          "push-particle: break-away at {:.3f} nN (predicted {:.3f} nN, {}), {} over {:.1f} nm of a {:.1f} nm push, "
          "{:.2f} nm off the line\n",
          1e9 * r.critical_force_N, 1e9 * r.predicted_critical_force_N, r.predicted_mode, r.mode, 1e9 * r.distance_m,
          1e9 * r.push_distance_m, 1e9 * r.lateral_deviation_m);
  } else if (o.name == "push-rod") {
    const auto r = experiment::run_push_rod(cfg, out, progress_bar(o.name));
    doc = {{"rotation_deg", r.rotation_deg},
           {"max_bending_strain", r.max_bending_strain},
           {"broken", r.broken},
           {"pieces", r.pieces},
           {"end_peak_force_N", r.end_peak_force_N},
           {"predicted_rotation_load_N", r.predicted_rotation_load_N},
           {"predicted_chain_rotation_load_N", r.predicted_chain_rotation_load_N},
           {"predicted_end_strain", r.predicted_end_strain},
           {"predicted_middle_strain", r.predicted_middle_strain},
           {"breaking_strain", r.breaking_strain}};
    if (!o.json)
      std::cout << fmt::format(
          "push-rod: the end push turned it {:.1f} deg at {:.1f} nN (the bending tube's statics {:.1f} nN, a rigid "
          "rod's {:.1f} nN, strain {:.2f} %); the middle push bent it to {:.2f} % (a rigid rod {:.2f} % at its "
          "threshold, breaks at {:.2f} %): {}, {} piece(s)\n",
          r.rotation_deg, 1e9 * r.end_peak_force_N, 1e9 * r.predicted_chain_rotation_load_N,
          1e9 * r.predicted_rotation_load_N, 100.0 * r.predicted_end_strain, 100.0 * r.max_bending_strain,
          100.0 * r.predicted_middle_strain, 100.0 * r.breaking_strain, r.broken ? "broken" : "whole", r.pieces);
  } else if (o.name == "drift") {
    const auto r = experiment::run_drift(cfg, out, progress_bar(o.name));
    const auto vec = [](const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
    doc = {{"drift_true_m_per_s", vec(r.drift_true_m_per_s)},
           {"drift_estimated_m_per_s", vec(r.drift_estimated_m_per_s)},
           {"error_uncompensated_m", r.error_uncompensated_m},
           {"predicted_error_uncompensated_m", r.predicted_error_uncompensated_m},
           {"error_compensated_m", r.error_compensated_m},
           {"predicted_error_compensated_m", r.predicted_error_compensated_m},
           {"rescans", r.rescans}};
    if (!o.json) {
      const double nm_min = 60e9;  // [m/s] -> [nm/min]
      std::cout << fmt::format(
          "drift: true {:.3f}, {:.3f}, {:.3f} nm/min, estimated {:.3f}, {:.3f}, {:.3f} nm/min from {} rescans; "
          "the held tip ends {:.2f} nm off its target uncompensated (predicted {:.2f}), {:.3f} nm compensated "
          "(the estimate's 1-sigma {:.3f})\n",
          nm_min * r.drift_true_m_per_s.x(), nm_min * r.drift_true_m_per_s.y(), nm_min * r.drift_true_m_per_s.z(),
          nm_min * r.drift_estimated_m_per_s.x(), nm_min * r.drift_estimated_m_per_s.y(),
          nm_min * r.drift_estimated_m_per_s.z(), r.rescans, 1e9 * r.error_uncompensated_m,
          1e9 * r.predicted_error_uncompensated_m, 1e9 * r.error_compensated_m, 1e9 * r.predicted_error_compensated_m);
    }
  } else if (o.name == "deform-sequence") {
    const auto r = experiment::run_deform_sequence(cfg, {}, out, true, progress_bar(o.name));
    nlohmann::json frames = nlohmann::json::array();
    for (const auto& f : r.frames) {
      frames.push_back({{"name", f.name},
                        {"png", f.png.string()},
                        {"fz_N", f.f_T_S.z()},
                        {"contact", f.in_contact},
                        {"dent_m", f.dent}});
      if (!o.json)
        std::cout << fmt::format("{:<8} Fz {:8.2f} nN  {:<10} dent {:5.2f} nm  {}\n", f.name, 1e9 * f.f_T_S.z(),
                                 f.in_contact ? "contact" : "free", 1e9 * f.dent, f.png.string());
    }
    doc = {{"frames", frames}, {"contact_sheet", r.contact_sheet.string()}};
  } else if (o.name == "loop-times") {
    experiment::LoopTimesParams lp;
    lp.graphics = graphics_frame_timer(cfg);
    const auto r = experiment::run_loop_times(cfg, lp, out);
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& row : r.rows) {
      rows.push_back({{"name", row.name}, {"paper_s", row.paper_s}, {"p50_s", row.p50_s}, {"p99_s", row.p99_s}});
      if (!o.json)
        std::cout << fmt::format("{:<18} paper {:>10}  here median {:9.2f} us  p99 {:9.2f} us\n", row.name,
                                 row.paper_s > 0 ? fmt::format("{:.1f} us", 1e6 * row.paper_s) : "-", 1e6 * row.p50_s,
                                 1e6 * row.p99_s);
    }
    doc = {{"rows", rows}, {"realtime", r.realtime}, {"missed", r.missed}};
  } else {
    throw InvalidParameter("NAME", o.name,
                           "must be touch-z, touch-xy, deform-sequence, loop-times, push-particle, push-rod or drift");
  }
  doc["out"] = out.string();
  if (o.json) {
    print_json(doc);
  } else {
    if (o.name == "deform-sequence") {
      std::cout << fmt::format("wrote the four frames and {}/contact_sheet.png\n", out.string());
    } else if (o.name == "loop-times") {
      std::cout << fmt::format("wrote {0}/table.md, {0}/summary.json\n", out.string());
    } else if (o.name == "push-rod") {
      std::cout << fmt::format(
          "wrote {0}/summary.json and, for the end and the middle push, {0}/end_trace.csv, {0}/end_before.png, "
          "{0}/end_after.png, {0}/middle_trace.csv, {0}/middle_before.png, {0}/middle_after.png\n",
          out.string());
    } else if (o.name == "drift") {
      std::cout << fmt::format("wrote {0}/trace.csv, {0}/summary.json, {0}/drift.png\n", out.string());
    } else if (o.name == "push-particle") {
      std::cout << fmt::format(
          "wrote {0}/trace.csv, {0}/summary.json, {0}/force.png, {0}/before.png, {0}/after.png, {0}/session.tnrec\n",
          out.string());
    } else {
      std::cout << fmt::format("wrote {0}/trace.csv, {0}/summary.json, {0}/force.png, {0}/session.tnrec\n",
                               out.string());
    }
  }
}

const RegisterCommand kExperiment("experiment", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand(
      "experiment",
      "Reproduce the paper's experiments (touch-z, touch-xy, deform-sequence, loop-times), push nano-objects "
      "(push-particle, push-rod) and compensate the stage's drift (drift)");
  auto o = std::make_shared<ExperimentOptions>();
  cmd->add_option("NAME", o->name,
                  "touch-z (Fig. 8), touch-xy (Fig. 9), deform-sequence (Fig. 10), loop-times (Table 1), "
                  "push-particle, push-rod or drift (10 minutes of drift, measured by rescans and compensated)")
      ->required();
  cmd->add_option("--config", o->config, "TOML configuration (default: the paper's values, configs/paper.toml)");
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  cmd->callback([o] { run_experiment(*o); });
});

}  // namespace
}  // namespace telenano::app
