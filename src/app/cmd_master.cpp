// `telenano master --device virtual|scripted|hand|replay [--fixture SPEC...] [--gui] [...]`: the
// operator's site: the haptic device and the bilateral controller on the
// real-time haptic thread (runtime::Session, unchanged) driving the slave
// station over DDS (telenano slave), headless or in the GUI (--gui: the view
// of the station's scan with the tip, the force and the dents the station
// reports, the mouse driving the virtual device). Ends when the scripted or
// replayed motion ends, after --seconds, on SIGINT/SIGTERM, or when the
// window is closed; logs the link statistics every --log-interval seconds on
// stderr; optionally recorded.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "command.hpp"
#include "loop_stats_json.hpp"
#include "master_gui_session.hpp"
#include "net_options.hpp"
#include "rescan_update_json.hpp"
#include "session_options.hpp"
#include "stop_signal.hpp"
#include "telenano/gui/gui_window.hpp"
#include "telenano/net/master_station.hpp"
#include "window_options.hpp"

namespace telenano::app {
namespace {

struct MasterOptions : SessionRunOptions {
  bool no_deadman = false;
  bool stop_slave = false;
  bool no_realtime = false;
  double fade = 15e-3;
  double connect_timeout = 10.0;
  double log_interval = 1.0;
  NetOptions net;
  // --gui and its window.
  bool gui = false;
  std::string view_surface;
  WindowOptions window;
};

// The link statistics on stderr every --log-interval seconds (0: never).
class LinkLog {
 public:
  LinkLog(net::MasterStation& station, double interval) : station_(station), every_(interval) {}
  void poll() {
    if (!every_.due()) return;
    std::cerr << link_line("master", station_.remote().link().snapshot())
              << fmt::format(", slave timeouts {}\n", station_.controller().state().warnings.slave_timeouts);
  }

 private:
  net::MasterStation& station_;
  Every every_;
};

// The GUI over the running station until its window closes, the session
// ends, or a signal comes. The station's publisher is off (the GUI reads the
// session's snapshots).
gui::GuiWindowSummary run_window(const MasterOptions& o, net::MasterStation& station, const std::string& where) {
  MasterGuiSession view(station, o.view_surface, where);
  gui::GuiSettings gs = gui::default_gui_settings();
  gs.stack = station.params().stack;
  gs.stack.surface = station.station().surface;
  gui::GuiWindowOptions w;
  apply_window_options(o.window, w);
  w.external_session = &view;
  runtime::Session& s = station.session();
  LinkLog log(station, o.log_interval);
  w.should_close = [&] {
    log.poll();
    return stop_signalled() || (view.started() && !s.running());
  };
  return gui::run_gui_window(gs, w);
}

// The rescans as the master saw them (docs/net.md, "Rescans").
nlohmann::json rescans_json(const std::vector<net::MasterRescan>& rescans) {
  nlohmann::json list = nlohmann::json::array();
  for (const net::MasterRescan& r : rescans) {
    list.push_back({{"index", r.index},
                    {"reason", r.reason},
                    {"status", r.status},
                    {"window_m", {r.window.x0, r.window.y0, r.window.width, r.window.height}},
                    {"requested_t_s", r.requested_t},
                    {"held_s", r.held_s},
                    {"t_start_s", r.t_start},
                    {"seconds", r.seconds},
                    {"px", {r.xres, r.yres}}});
    list.back().update(rescan_update_json(r.update));
  }
  return list;
}

void run_master(const MasterOptions& o) {
  check_run_seconds(o.seconds);
  check_window_options(o.window);  // before connecting
  const std::string& shot = o.window.screenshot;
  // --view-surface: the local copy of the station's scan, for the GUI's view and the fixtures.
  if (!o.gui && (!shot.empty() || (!o.view_surface.empty() && o.stack.fixtures.empty())))
    throw InvalidParameter(!shot.empty() ? "--screenshot" : "--view-surface", !shot.empty() ? shot : o.view_surface,
                           "needs --gui (or, for --view-surface, a --fixture)");
  check_interval("--log-interval", o.log_interval, "no log");
  net::MasterStationParams p;
  p.stack = to_stack_config(o.stack);
  p.stack.require_deadman = !o.no_deadman;
  p.stack.session.duration = o.seconds;
  p.stack.session.stop_when_device_finishes = true;
  p.stack.session.realtime = !o.no_realtime;
  p.remote.link = to_link_params(o.net);
  p.remote.priority = o.no_realtime ? 0 : kNetworkThreadPriority;
  p.fade = o.fade;
  p.connect_timeout = o.connect_timeout;
  p.publish_state = !o.gui;  // the GUI is then the session's viewer-thread reader
  // In the GUI the Rescan panel asks for rescans whatever the flags say.
  p.rescans = o.rescan.any() || o.gui;
  p.poll_rescans = !o.gui;  // the GUI's thread polls them, once a frame
  p.local_scan = o.view_surface;
  if (p.rescans) {
    const runtime::RescanPolicy policy = o.rescan.policy("");
    p.rescan.px = static_cast<std::uint32_t>(std::min<std::size_t>(o.rescan.px, 1u << 20));
    p.rescan.line_rate = o.rescan.line_rate;
    p.rescan.size = o.rescan.size;
    p.rescan.after_push = policy.after_push;
    p.rescan.every = policy.every;
    p.rescan.reference = policy.reference;
    p.rescan.compensate_drift = policy.compensate_drift;
  }

  install_stop_signals();
  net::Domain domain(to_domain_params(o.net, !o.no_realtime));
  std::cerr << security_line(domain);
  net::MasterStation station(domain, p);
  const net::StationConfigMessage& sc = station.station();
  const std::string where = fmt::format("domain {} namespace \"{}\"", o.net.domain, o.net.ns);
  std::cerr << fmt::format(
      "master station on DDS {} ({} configuration): slave {} at {} Hz, "
      "link timeout {} ms, force fade {} ms\n",
      where, net::config_source(domain.params()), sc.surface, sc.rate_hz, 1e3 * p.remote.link.timeout, 1e3 * p.fade);
  runtime::Session& s = station.session();
  std::unique_ptr<runtime::Recorder> recorder;
  if (!o.record.empty())
    recorder = runtime::start_recording(
        s, o.record,
        fmt::format("telenano master: slave {} device {} profile {} alpha_p {} alpha_f {}", sc.surface, p.stack.device,
                    p.stack.profile.name, p.stack.position_scale, p.stack.force_scale));
  gui::GuiWindowSummary window;
  bool window_closed = false;  // by its user, the session still running
  if (o.gui) {
    window = run_window(o, station, where);
    window_closed = s.running() && !stop_signalled();
  } else {
    station.start();
    LinkLog log(station, o.log_interval);
    while (s.running() && !stop_signalled()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      log.poll();
    }
  }
  // The link as the session left it, its last command written, before the
  // announced end and its silence.
  s.stop();
  (void)station.remote().wait_sent(0.1);
  const net::LinkSnapshot link = station.remote().link().snapshot();
  station.stop();
  if (recorder) runtime::stop_recording(s, *recorder);
  if (o.stop_slave) {
    station.remote().request_stop();
    // The network thread sends it within a millisecond; the reliable writer
    // then lingers on deletion until the station acknowledged it.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }

  const runtime::LoopStats& st = s.stats();
  const control::ControllerWarnings& w = station.controller().state().warnings;
  nlohmann::json doc = session_json(s);
  doc.update({{"link", link_json(link)},
              {"echoed", station.remote().echoed()},
              {"superseded", station.remote().superseded()},
              {"holding_states", station.remote().holding_states()},
              {"send_delay_us", percentiles_us(station.remote().send_delay())},
              {"slave_timeouts", w.slave_timeouts},
              {"passivity_ticks", w.passivity_ticks},
              {"commands_rejected_by_slave", station.remote().last_state().commands_rejected},
              {"stopped_by", stop_signalled() ? "signal"
                             : window_closed  ? "window"
                                              : "end"}});
  doc["fixtures"] = fixtures_json(station.controller());
  if (station.rescans() != nullptr) doc["rescans"] = rescans_json(station.rescans()->rescans());
  if (station.rescans() != nullptr && p.rescan.compensate_drift) {
    const imaging::DriftEstimator drift = station.rescans()->drift();
    const Vec3 v = drift.velocity();
    doc["drift_estimated_m_per_s"] = {v.x(), v.y(), v.z()};
    doc["drift_measurements"] = drift.size();
  }
  if (o.gui) doc["gui"] = {{"frames", window.frames}, {"dents_shown", window.dents_shown}, {"error", window.error}};
  const auto recording = add_recording_json(doc, o.record, recorder.get());
  if (recording) doc["max_hand_force_N"] = recording->max_hand_force;
  if (o.json) {
    print_json(doc);
    return;
  }
  std::cout << fmt::format("{} ticks at {} Hz ({:.3f} s), SCHED_FIFO {}, {} missed deadlines, {} slave timeouts\n",
                           s.ticks(), p.stack.session.rate_hz, doc["seconds"].get<double>(),
                           s.realtime_granted() ? "granted" : "not granted", st.missed.load(), w.slave_timeouts);
  std::cout << link_line("master", link) << '\n';
  if (station.rescans() != nullptr)
    for (const net::MasterRescan& r : station.rescans()->rescans())
      std::cout << fmt::format("rescan {} ({}): {}, held {:.2f} s, {} sphere(s) found, {} moved\n", r.index, r.reason,
                               r.status, r.held_s, r.update.detected, r.update.moved);
  for (const auto& f : doc["fixtures"]["set"]) std::cout << "fixture " << f.get<std::string>() << '\n';
  if (recording) std::cout << recording_line(o.record, *recording);
}

const RegisterCommand kMaster("master", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand(
      "master", "Run the operator's site, headless or in the GUI, against a slave station over DDS");
  auto o = std::make_shared<MasterOptions>();
  add_operator_options(*cmd, o->stack, "virtual (headless: holds still), scripted, hand (simulated operator) or replay",
                       "Switch the passivity controller off (on by default over the network)");
  add_fixture_option(*cmd, o->stack.fixtures);
  cmd->add_option("--seconds", o->seconds, "Longest loop time [s] (0: until stopped)")->capture_default_str();
  cmd->add_option("--record", o->record, "Record every tick into this session file");
  cmd->add_flag("--no-deadman", o->no_deadman,
                "Do not wait for the deadman button: after a link loss control resumes as soon as the link is back "
                "(with the deadman, release and press it again)");
  cmd->add_flag("--stop-slave", o->stop_slave, "Ask the slave station to stop when this run ends");
  cmd->add_flag("--no-realtime", o->no_realtime, "Do not ask for SCHED_FIFO");
  cmd->add_option("--fade", o->fade, "Force fade before the link timeout [s], <= --link-timeout")
      ->capture_default_str();
  cmd->add_option("--connect-timeout", o->connect_timeout, "Wait this long for the slave station [s]")
      ->capture_default_str();
  cmd->add_option("--log-interval", o->log_interval, "Link statistics on stderr every this long [s] (0: none)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print a JSON summary");
  cmd->add_flag("--gui", o->gui,
                "Run in the GUI (needs a display, or xvfb-run): the station's scan, the tip, the force and the dents, "
                "the mouse driving the virtual device; closing the window ends the run");
  cmd->add_option("--view-surface", o->view_surface,
                  "With --gui or --fixture: a local copy of the station's scan to show and to hold the fixtures "
                  "on (default: the station's own spec)");
  add_window_options(*cmd, o->window, " (with --gui)");
  add_rescan_options(*cmd, o->rescan);
  add_net_options(*cmd, o->net);
  add_security_options(*cmd, o->net, "master");
  cmd->callback([o] { run_master(*o); });
});

}  // namespace
}  // namespace telenano::app
