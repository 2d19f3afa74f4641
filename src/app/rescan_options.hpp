// Command-line options of a session's rescans (run; docs/imaging.md,
// "Local rescans"), and their summary in JSON.
#pragma once

#include <algorithm>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "parse_values.hpp"
#include "rescan_update_json.hpp"
#include "telenano/runtime/session_rescans.hpp"

namespace telenano::app {

struct RescanOptions {
  bool after_push = false;
  double every = 0.0;
  std::string at;  // X,Y [m]
  std::size_t px = 64;
  double line_rate = 8.0;
  double size = 300e-9;
  bool compensate_drift = false;

  bool any() const noexcept { return after_push || every > 0.0 || compensate_drift; }
  runtime::RescanSettings settings() const {
    runtime::RescanSettings s;
    s.px = px;
    s.line_rate = line_rate;
    s.size = size;
    return s;
  }
  runtime::RescanPolicy policy(const std::string& folder) const {
    runtime::RescanPolicy p;
    p.after_push = after_push;
    p.every = every;
    if (every > 0.0) {
      if (at.empty()) throw InvalidParameter("--rescan-at", "", "is needed with --rescan-every: the reference X,Y [m]");
      const auto xy = parse_numbers<2>("--rescan-at", at, ',', "expects X,Y [m]");
      p.reference = Vec3(xy[0], xy[1], 0.0);
    }
    p.folder = folder;
    p.compensate_drift = compensate_drift;
    return p;
  }
};

inline void add_rescan_options(CLI::App& cmd, RescanOptions& o) {
  cmd.add_flag("--rescan-after-push", o.after_push,
               "Rescan where objects moved once a push has ended (the operator held meanwhile)");
  cmd.add_option("--rescan-every", o.every, "Rescan the reference feature (--rescan-at) this often [s]");
  cmd.add_option("--rescan-at", o.at, "Reference feature X,Y in S [m]");
  cmd.add_option("--rescan-px", o.px, "Rescan pixels per side")->capture_default_str();
  cmd.add_option("--rescan-line-rate", o.line_rate, "Rescan lines per second [Hz]")->capture_default_str();
  cmd.add_option("--rescan-size", o.size, "Rescan window side [m]")->capture_default_str();
  cmd.add_flag("--compensate-drift", o.compensate_drift,
               "Feed the drift the reference rescans measure forward to the stage (needs --rescan-every)");
}

// The rescans, how far the picture's spheres are from the world's at the end,
// and the drift: the stage's true rates, those measured, and what the
// feed-forward left of the drift at loop time t_end [s].
inline void add_rescans_json(nlohmann::json& doc, const runtime::SessionRescans& r, double t_end) {
  nlohmann::json list = nlohmann::json::array();
  for (const runtime::Rescan& s : r.rescanner().rescans()) {
    list.push_back({{"index", s.index},
                    {"reason", s.reason},
                    {"t_start_s", s.t_start},
                    {"seconds", s.seconds},
                    {"window_m", {s.window.x0, s.window.y0, s.window.width, s.window.height}},
                    {"file", r.file_of(s.index)}});
    list.back().update(rescan_update_json(s.update));
  }
  doc["rescans"] = list;
  // Each sphere of the world against the nearest the picture holds [m].
  double worst = 0.0;
  const objects::Scene truth = r.replica().scene();
  for (const objects::Sphere& t : truth.spheres) {
    double best = std::numeric_limits<double>::infinity();
    for (const objects::Sphere& p : r.rescanner().picture().scene().spheres)
      best = std::min(best, (p.centre_S - t.centre_S).head<2>().norm());
    worst = std::max(worst, best);
  }
  if (!truth.spheres.empty()) doc["picture_error_m"] = worst;
  const Vec3 rate = r.rescanner().drift_at(1.0), est = r.drift().velocity();
  doc["drift_true_m_per_s"] = {rate.x(), rate.y(), rate.z()};
  doc["drift_estimated_m_per_s"] = {est.x(), est.y(), est.z()};
  doc["drift_measurements"] = r.drift().size();
  doc["drift_residual_m"] = (r.rescanner().drift_at(t_end) - r.rescanner().compensation_at(t_end)).norm();
}

}  // namespace telenano::app
