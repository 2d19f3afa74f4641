#include "telenano/experiment/named_run.hpp"

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/experiment/deform_sequence.hpp"
#include "telenano/experiment/drift.hpp"
#include "telenano/experiment/push_particle.hpp"
#include "telenano/experiment/push_rod.hpp"

namespace telenano::experiment {

namespace {

// What the hand felt in a touch, as both touches' --json gives it (summary.json has the same keys).
nlohmann::json hand_keys(const HandMetrics& m) {
  return {{"hand_jitter_N", m.jitter_N}, {"hand_peak_N", m.peak_N}, {"free_rms_N", m.free_rms_N}};
}

}  // namespace

const std::vector<std::string>& experiment_names() {
  static const std::vector<std::string> names{"touch-z",  "touch-xy", "deform-sequence", "loop-times", "push-particle",
                                              "push-rod", "drift"};
  return names;
}

ExperimentConfig default_config(std::string_view name) {
  // The pushing experiments and drift start from their own defaults
  // (configs/push-particle.toml, push-rod.toml, drift.toml).
  if (name == "push-rod") return push_rod_config();
  if (name == "drift") return drift_config();
  if (name == "push-particle") return push_config();
  return paper_config();
}

NamedRun run_named(std::string_view name, const ExperimentConfig& config, const std::filesystem::path& out,
                   const Progress& progress, const FrameTimer& graphics) {
  std::string text;
  nlohmann::json doc;
  if (name == "touch-z") {
    const auto r = run_touch_z(config, out, progress);
    doc = {{"pull_off_N", r.pull_off_N},
           {"max_repulsive_N", r.max_repulsive_N},
           {"jump_in_separation_m", r.jump_in_separation_m},
           {"jump_off_separation_m", r.jump_off_separation_m},
           {"predicted_jump_in_separation_m", r.predicted.jump_in_separation},
           {"predicted_jump_off_separation_m", r.predicted.jump_off_separation}};
    doc.update(hand_keys(r.hand));
    text += fmt::format(
        "touch-z: pull-off {:.1f} nN, max repulsive {:.1f} nN, jump-in at {:.3f} nm (predicted {:.3f}), "
        "jump-off at {:.3f} nm (predicted {:.3f})\n",
        1e9 * r.pull_off_N, 1e9 * r.max_repulsive_N, 1e9 * r.jump_in_separation_m, 1e9 * r.predicted.jump_in_separation,
        1e9 * r.jump_off_separation_m, 1e9 * r.predicted.jump_off_separation);
  } else if (name == "touch-xy") {
    const auto r = run_touch_xy(config, out, progress);
    doc = {{"fx_min_N", r.fx_min_N},
           {"fx_max_N", r.fx_max_N},
           {"fy_min_N", r.fy_min_N},
           {"fy_max_N", r.fy_max_N},
           {"contact_ticks", r.contact_ticks}};
    doc.update(hand_keys(r.hand));
    text += fmt::format("touch-xy: Fx from {:.1f} to {:.1f} nN, Fy from {:.1f} to {:.1f} nN, {} ticks in contact\n",
                        1e9 * r.fx_min_N, 1e9 * r.fx_max_N, 1e9 * r.fy_min_N, 1e9 * r.fy_max_N, r.contact_ticks);
  } else if (name == "push-particle") {
    const auto r = run_push_particle(config, out, progress);
    doc = {{"critical_force_N", r.critical_force_N},
           {"predicted_critical_force_N", r.predicted_critical_force_N},
           {"mode", r.mode},
           {"push_distance_m", r.push_distance_m},
           {"distance_m", r.distance_m},
           {"lateral_deviation_m", r.lateral_deviation_m}};
    text += fmt::format(
        "push-particle: break-away at {:.3f} nN (predicted {:.3f} nN, {}), {} over {:.1f} nm of a {:.1f} nm push, "
        "{:.2f} nm off the line\n",
        1e9 * r.critical_force_N, 1e9 * r.predicted_critical_force_N, r.predicted_mode, r.mode, 1e9 * r.distance_m,
        1e9 * r.push_distance_m, 1e9 * r.lateral_deviation_m);
  } else if (name == "push-rod") {
    const auto r = run_push_rod(config, out, progress);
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
    text += fmt::format(
        "push-rod: the end push turned it {:.1f} deg at {:.1f} nN (the bending tube's statics {:.1f} nN, a rigid "
        "rod's {:.1f} nN, strain {:.2f} %); the middle push bent it to {:.2f} % (a rigid rod {:.2f} % at its "
        "threshold, breaks at {:.2f} %): {}, {} piece(s)\n",
        r.rotation_deg, 1e9 * r.end_peak_force_N, 1e9 * r.predicted_chain_rotation_load_N,
        1e9 * r.predicted_rotation_load_N, 100.0 * r.predicted_end_strain, 100.0 * r.max_bending_strain,
        100.0 * r.predicted_middle_strain, 100.0 * r.breaking_strain, r.broken ? "broken" : "whole", r.pieces);
  } else if (name == "drift") {
    const auto r = run_drift(config, out, progress);
    const auto vec = [](const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
    doc = {{"drift_true_m_per_s", vec(r.drift_true_m_per_s)},
           {"drift_estimated_m_per_s", vec(r.drift_estimated_m_per_s)},
           {"error_uncompensated_m", r.error_uncompensated_m},
           {"predicted_error_uncompensated_m", r.predicted_error_uncompensated_m},
           {"error_compensated_m", r.error_compensated_m},
           {"predicted_error_compensated_m", r.predicted_error_compensated_m},
           {"rescans", r.rescans}};
    {
      const double nm_min = 60e9;  // [m/s] -> [nm/min]
      text += fmt::format(
          "drift: true {:.3f}, {:.3f}, {:.3f} nm/min, estimated {:.3f}, {:.3f}, {:.3f} nm/min from {} rescans; "
          "the held tip ends {:.2f} nm off its target uncompensated (predicted {:.2f}), {:.3f} nm compensated "
          "(the estimate's 1-sigma {:.3f})\n",
          nm_min * r.drift_true_m_per_s.x(), nm_min * r.drift_true_m_per_s.y(), nm_min * r.drift_true_m_per_s.z(),
          nm_min * r.drift_estimated_m_per_s.x(), nm_min * r.drift_estimated_m_per_s.y(),
          nm_min * r.drift_estimated_m_per_s.z(), r.rescans, 1e9 * r.error_uncompensated_m,
          1e9 * r.predicted_error_uncompensated_m, 1e9 * r.error_compensated_m, 1e9 * r.predicted_error_compensated_m);
    }
  } else if (name == "deform-sequence") {
    const auto r = run_deform_sequence(config, {}, out, true, progress);
    nlohmann::json frames = nlohmann::json::array();
    for (const auto& f : r.frames) {
      frames.push_back({{"name", f.name},
                        {"png", f.png.string()},
                        {"fz_N", f.f_T_S.z()},
                        {"contact", f.in_contact},
                        {"dent_m", f.dent}});
      text += fmt::format("{:<8} Fz {:8.2f} nN  {:<10} dent {:5.2f} nm  {}\n", f.name, 1e9 * f.f_T_S.z(),
                          f.in_contact ? "contact" : "free", 1e9 * f.dent, f.png.string());
    }
    doc = {{"frames", frames}, {"contact_sheet", r.contact_sheet.string()}};
  } else if (name == "loop-times") {
    LoopTimesParams lp;
    lp.graphics = graphics;
    const auto r = run_loop_times(config, lp, out);
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& row : r.rows) {
      rows.push_back({{"name", row.name}, {"paper_s", row.paper_s}, {"p50_s", row.p50_s}, {"p99_s", row.p99_s}});
      text += fmt::format("{:<18} paper {:>10}  here median {:9.2f} us  p99 {:9.2f} us\n", row.name,
                          row.paper_s > 0 ? fmt::format("{:.1f} us", 1e6 * row.paper_s) : "-", 1e6 * row.p50_s,
                          1e6 * row.p99_s);
    }
    doc = {{"rows", rows}, {"realtime", r.realtime}, {"missed", r.missed}};
  } else {
    throw InvalidParameter("NAME", name,
                           "must be touch-z, touch-xy, deform-sequence, loop-times, push-particle, push-rod or drift");
  }
  doc["out"] = out.string();
  return {std::move(doc), std::move(text)};
}

}  // namespace telenano::experiment
