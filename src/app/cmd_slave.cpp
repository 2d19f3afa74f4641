// `telenano slave --surface FILE|synthetic:NAME [--config FILE] [...]`: the
// slave station. The simulated AFM over the scan, run by its own loop and
// driven by the master station's commands over DDS (telenano master), its
// state published on rt/<namespace>/slave/... (docs/net.md). Runs until
// SIGINT or SIGTERM, --seconds, or a master's stop request; logs the link
// statistics every --log-interval seconds on stderr and prints a summary.
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "command.hpp"
#include "loop_stats_json.hpp"
#include "net_options.hpp"
#include "stack_options.hpp"
#include "stop_signal.hpp"
#include "telenano/core/error.hpp"
#include "telenano/experiment/config.hpp"
#include "telenano/net/slave_station.hpp"

namespace telenano::app {
namespace {

struct SlaveOptions {
  std::string surface;
  std::string objects;
  std::string config;
  int channel = -1;
  double clearance = 20e-9;
  double max_force = 0.0;
  std::uint64_t seed = 1;
  double rate = 1000.0;
  double seconds = 0.0;
  bool no_realtime = false;
  bool no_ros_mirrors = false;
  double log_interval = 1.0;
  bool json = false;
  NetOptions net;
  // Which of the instrument flags were given (they override the config file).
  const CLI::Option* channel_opt = nullptr;
  const CLI::Option* clearance_opt = nullptr;
  const CLI::Option* seed_opt = nullptr;
  const CLI::Option* max_force_opt = nullptr;
  const CLI::Option* rate_opt = nullptr;
};

nlohmann::json commands_json(const net::ValidatorCounts& c) {
  return {{"accepted", c.accepted},     {"rejected", c.rejected()},       {"malformed", c.malformed},
          {"non_finite", c.non_finite}, {"out_of_range", c.out_of_range}, {"foreign", c.foreign},
          {"stale", c.stale},           {"rate_limited", c.rate_limited}};
}

void run_slave(const SlaveOptions& o) {
  check_run_seconds(o.seconds);
  check_interval("--log-interval", o.log_interval, "no log");
  net::SlaveStationParams p;
  net::DomainParams dp = to_domain_params(o.net, !o.no_realtime);
  if (!o.config.empty()) {
    const experiment::ExperimentConfig c = experiment::load_config(o.config);
    p.stack = c.stack;
    // [security] dir and enclave, unless --security names another keystore.
    if (dp.security_dir.empty()) dp.security_dir = c.security.dir;
    if (o.net.security.empty() && !c.security.enclave.empty()) dp.enclave = c.security.enclave;
  }
  p.stack.surface = o.surface;
  if (!o.objects.empty()) p.stack.objects_file = o.objects;
  if (o.config.empty() || o.channel_opt->count() > 0) p.stack.channel = o.channel;
  if (o.config.empty() || o.clearance_opt->count() > 0) p.stack.start_clearance = o.clearance;
  if (o.config.empty() || o.seed_opt->count() > 0) p.stack.afm.seed = o.seed;
  if (o.max_force_opt->count() > 0) p.stack.afm.protection.max_force = o.max_force;
  if (o.config.empty() || o.rate_opt->count() > 0) p.stack.session.rate_hz = o.rate;
  p.stack.session.duration = o.seconds;
  p.stack.session.realtime = !o.no_realtime;
  p.ros_mirrors = !o.no_ros_mirrors;
  p.link = to_link_params(o.net);

  install_stop_signals();
  net::Domain domain(dp);
  std::cerr << security_line(domain);
  net::SlaveStation station(domain, p);
  const net::StationConfigMessage& cfg = station.config();
  std::cerr << fmt::format(
      "slave station on DDS domain {} namespace \"{}\" ({} configuration): {} ({} x {} px, {} objects), {} Hz x {} "
      "substeps, link timeout {} ms\n",
      o.net.domain, o.net.ns, net::config_source(domain.params()), cfg.surface, cfg.scan_xres, cfg.scan_yres,
      station.objects().size(), cfg.rate_hz, cfg.substeps, 1e3 * cfg.link_timeout);
  station.start();
  Every log(o.log_interval);
  while (station.running() && !stop_signalled()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (log.due()) {
      const net::SlaveStationStats s = station.stats();
      std::cerr << link_line("slave", s.link)
                << fmt::format(", commands {} accepted {} rejected, {}\n", s.commands.accepted, s.commands.rejected(),
                               s.holding ? "holding" : "driven");
    }
  }
  station.stop();

  const net::SlaveStationStats s = station.stats();
  const runtime::LoopStats& ls = station.loop_stats();
  nlohmann::json doc{
      {"ticks", s.ticks},
      {"seconds", static_cast<double>(s.ticks) / cfg.rate_hz},
      {"rate_hz", cfg.rate_hz},
      {"substeps", cfg.substeps},
      {"objects", station.objects().size()},
      {"object_states", s.object_states},
      {"realtime", station.realtime_granted()},
      {"missed", s.missed},
      {"tick_us", percentiles_us(ls[runtime::LoopComponent::kTick])},
      {"period_error_us", percentiles_us(ls[runtime::LoopComponent::kPeriodError])},
      {"commands", commands_json(s.commands)},
      {"link", link_json(s.link)},
      {"holds", s.holds},
      {"resumes", s.resumes},
      {"releases", s.releases},
      {"holding", s.holding},
      {"max_hold_drift_m", s.max_hold_drift},
      {"max_attractive_N", s.fz_min},
      {"max_repulsive_N", s.fz_max},
      {"instrument",
       {{"rejected", s.rejected_by_instrument}, {"stage_clamps", s.stage_clamps}, {"rate_limits", s.rate_limits}}},
      {"slave_fault", slave::to_string(s.fault)},
      {"stopped_by", s.stop_requested ? "master" : (stop_signalled() ? "signal" : "seconds")}};
  if (o.json) {
    print_json(doc);
    return;
  }
  std::cout << fmt::format("{} ticks at {} Hz, SCHED_FIFO {}, {} missed deadlines\n", s.ticks, cfg.rate_hz,
                           station.realtime_granted() ? "granted" : "not granted", s.missed);
  std::cout << fmt::format(
      "commands: {} accepted, {} rejected ({} malformed, {} non-finite, {} out of range, "
      "{} foreign, {} stale, {} rate-limited)\n",
      s.commands.accepted, s.commands.rejected(), s.commands.malformed, s.commands.non_finite, s.commands.out_of_range,
      s.commands.foreign, s.commands.stale, s.commands.rate_limited);
  std::cout << link_line("slave", s.link) << '\n';
  std::cout << fmt::format("holds after link loss {}, resumed {}, Fz from {:.2f} to {:.2f} nN\n", s.holds, s.resumes,
                           1e9 * s.fz_min, 1e9 * s.fz_max);
}

const RegisterCommand kSlave("slave", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand("slave", "Run the slave station (simulated AFM) for a master over DDS");
  auto o = std::make_shared<SlaveOptions>();
  cmd->add_option("--surface", o->surface, "Scan file or synthetic:NAME[,key=value...]")->required();
  add_objects_option(*cmd, o->objects);
  cmd->add_option("--config", o->config, "TOML configuration (configs/paper.toml keys; the flags below override it)");
  o->channel_opt =
      cmd->add_option("--channel", o->channel, "Channel id of the scan (default: the first height channel)");
  o->clearance_opt =
      cmd->add_option("--clearance", o->clearance, "Tip above the surface at the start [m]")->capture_default_str();
  o->seed_opt = cmd->add_option("--seed", o->seed, "Noise seed of the simulated AFM")->capture_default_str();
  o->max_force_opt =
      cmd->add_option("--max-force", o->max_force,
                      "The station's Fz_max [N]: past it the probe-broken fault latches and motion "
                      "towards the sample stops, whatever the master sends (default: eq. 3 of the cantilever)");
  o->rate_opt = cmd->add_option("--rate", o->rate, "Station loop rate [Hz], 100 .. 20000")->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "Stop after this long [s] (0: until SIGINT/SIGTERM or a master's stop)")
      ->capture_default_str();
  cmd->add_flag("--no-realtime", o->no_realtime, "Do not ask for SCHED_FIFO");
  cmd->add_flag("--no-ros-mirrors", o->no_ros_mirrors, "Do not publish tip_position and tip_wrench");
  cmd->add_option("--log-interval", o->log_interval, "Link statistics on stderr every this long [s] (0: none)")
      ->capture_default_str();
  add_json_net_and_run(*cmd, o, run_slave, "slave");
});

}  // namespace
}  // namespace telenano::app
