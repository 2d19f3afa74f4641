// `telenano watch [--seconds S] [--interval S] [--json]`: a read-only view of
// a running session on a DDS domain and namespace. It only subscribes
// (net::Watcher), so any number of viewers can watch without disturbing the
// stations. Prints a line every --interval seconds (tip position, force,
// contact, the master's force and status, the stream's losses) and a summary
// at the end (after --seconds, or on SIGINT/SIGTERM).
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "command.hpp"
#include "net_options.hpp"
#include "stop_signal.hpp"
#include "telenano/control/bilateral_controller.hpp"
#include "telenano/core/error.hpp"
#include "telenano/net/watcher.hpp"

namespace telenano::app {
namespace {

struct WatchOptions {
  double seconds = 0.0;
  double interval = 1.0;
  bool json = false;
  NetOptions net;
};

std::string status_line(const net::WatchStats& s) {
  std::string line;
  if (s.slave_states > 0) {
    const slave::SlaveReading& r = s.last_state.reading;
    line += fmt::format("slave t {:.3f} s, tip ({:.2f}, {:.2f}, {:.2f}) um, Fz {:.2f} nN{}{}", r.t, 1e6 * r.p_ST.x(),
                        1e6 * r.p_ST.y(), 1e6 * r.p_ST.z(), 1e9 * r.f_T_S.z(), r.in_contact ? ", contact" : "",
                        s.last_state.holding ? ", holding" : "");
  } else {
    line += "no slave state yet";
  }
  if (s.master_states > 0)
    line += fmt::format(" | master |f| {:.3f} N, {}, rtt p50 {:.0f} us", s.last_master.f_DM.norm(),
                        control::to_string(static_cast<control::ControlStatus>(s.last_master.control_status)),
                        1e6 * s.last_master.rtt_p50);
  if (s.objects.size() > 0) line += fmt::format(" | {} objects", s.objects.size());
  line += fmt::format(" | {} states, {} lost\n", s.slave_states, s.slave_stream.lost);
  return line;
}

// The station's objects now: id, type, axis ends in S [m] (a sphere's both
// at its centre), radius [m], material and mode.
nlohmann::json object_list_json(const net::ObjectTable& table) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [id, m] : table.states()) {
    const Vec3 &a = m.end0_S, &b = m.end1_S;
    list.push_back({{"id", id},
                    {"type", m.kind == net::ObjectKind::kSphere ? "sphere" : "rod"},
                    {"end0_m", {a.x(), a.y(), a.z()}},
                    {"end1_m", {b.x(), b.y(), b.z()}},
                    {"radius_m", m.radius},
                    {"material", m.material},
                    {"mode", m.mode},
                    {"version", m.version}});
  }
  return list;
}

void run_watch(const WatchOptions& o) {
  check_run_seconds(o.seconds);
  check_interval("--interval", o.interval, "summary only");
  install_stop_signals();
  net::Domain domain(to_domain_params(o.net));
  std::cerr << security_line(domain);
  net::Watcher watcher(domain, to_link_params(o.net));
  const auto t0 = std::chrono::steady_clock::now();
  const auto end = t0 + std::chrono::duration<double>(o.seconds);
  Every status(o.interval);
  while (!stop_signalled() && (o.seconds == 0.0 || std::chrono::steady_clock::now() < end)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (status.due()) std::cerr << status_line(watcher.stats());
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const net::WatchStats s = watcher.stats();
  nlohmann::json doc{{"seconds", elapsed},
                     {"slave_states", s.slave_states},
                     {"master_states", s.master_states},
                     {"tip_positions", s.tip_positions},
                     {"tip_wrenches", s.tip_wrenches},
                     {"slave_state_rate_hz", elapsed > 0.0 ? static_cast<double>(s.slave_states) / elapsed : 0.0},
                     {"max_attractive_N", s.fz_min},
                     {"max_repulsive_N", s.fz_max},
                     {"max_hand_force_N", s.max_hand_force},
                     {"slave_stream", link_json(s.slave_stream)},
                     {"objects", s.objects.size()},
                     {"object_states", s.object_states},
                     {"object_list", object_list_json(s.objects)}};
  if (s.have_station)
    doc["station"] = {{"surface", s.station.surface},
                      {"rate_hz", s.station.rate_hz},
                      {"link_timeout_s", s.station.link_timeout},
                      {"max_force_N", s.station.max_force},
                      {"range_min_m", {s.station.range_min.x(), s.station.range_min.y(), s.station.range_min.z()}},
                      {"range_max_m", {s.station.range_max.x(), s.station.range_max.y(), s.station.range_max.z()}}};
  if (s.have_master)
    doc["master"] = {{"device", s.master.device},          {"device_model", s.master.device_model},
                     {"rate_hz", s.master.rate_hz},        {"architecture", s.master.architecture},
                     {"alpha_p", s.master.position_scale}, {"alpha_f", s.master.force_scale},
                     {"passivity", s.master.passivity}};
  if (o.json) {
    print_json(doc);
    return;
  }
  std::cout << status_line(s);
  std::cout << fmt::format("{} slave states ({:.0f} Hz), {} master states, Fz from {:.2f} to {:.2f} nN\n",
                           s.slave_states, doc["slave_state_rate_hz"].get<double>(), s.master_states, 1e9 * s.fz_min,
                           1e9 * s.fz_max);
}

const RegisterCommand kWatch("watch", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand("watch", "Watch a networked session read-only (subscribes, never publishes)");
  auto o = std::make_shared<WatchOptions>();
  cmd->add_option("--seconds", o->seconds, "Stop after this long [s] (0: until SIGINT/SIGTERM)")->capture_default_str();
  cmd->add_option("--interval", o->interval, "A status line on stderr every this long [s] (0: none)")
      ->capture_default_str();
  add_json_net_and_run(*cmd, o, run_watch, "watch");
});

}  // namespace
}  // namespace telenano::app
