// `telenano bench net [--count N] [--rate HZ] [--json]`: the 1 kHz bilateral
// exchange over loopback between two processes. The bench forks the slave
// station itself (before any DDS entity exists), then runs the master
// station in this process: scripted approach-retract -> controller ->
// RemoteSlave -> DDS -> slave station (simulated AFM) -> DDS -> RemoteSlave,
// N commands at HZ. Prints {"rtt_us": {"p50", "p99", "max"}, "lost",
// "rate_hz", ...}: rtt is each command's round trip as the master's network
// side sees it (write of the command to the arrival of the state that echoes
// it, minus the station's hold time, which is its answer in the listener);
// lost = commands written whose echo never came back.
// Baseline in the same run: the same message types echoed by a bare DDS
// listener in the same child process (no station, no loops), which is what
// Cyclone DDS and the loopback cost by themselves.
// Goals on this machine: p50 <= 100 us, p99 <= 250 us, 0 lost in 10,000.
// With --security DIR both stations run with DDS Security (the keystore's
// enclaves master and slave) and the same bench runs first without it, in
// the same invocation: "baseline_insecure" (goal: secure p50 <= 1.5 x it).
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "loop_stats_json.hpp"
#include "net_options.hpp"
#include "telenano/core/error.hpp"
#include "telenano/net/link_bench.hpp"

namespace telenano::app {
namespace {

struct BenchNetOptions {
  std::uint64_t count = 10000;
  double rate = 1000.0;
  bool json = false;
  bool no_baseline = false;
  bool no_realtime = false;
  NetOptions net;
};

nlohmann::json us3(const runtime::DurationSummary& s) {
  return {{"p50", 1e-3 * s.p50}, {"p99", 1e-3 * s.p99}, {"max", 1e-3 * s.max}};
}

nlohmann::json station_json(const net::LinkBenchStation& s) {
  return {{"rtt_us", {{"p50", 1e6 * s.rtt_p50}, {"p99", 1e6 * s.rtt_p99}, {"max", 1e6 * s.rtt_max}}},
          {"received", s.received},
          {"lost", s.lost},
          {"accepted", s.accepted},
          {"rejected", s.rejected},
          {"realtime", s.realtime},
          {"missed", s.missed},
          {"tick_us", percentiles_us(s.tick)}};
}

void run_bench_net(const BenchNetOptions& o) {
  if (o.count < 100 || o.count > 10000000)
    throw InvalidParameter("--count", static_cast<double>(o.count), "must be in [100, 1e7]");
  if (!(std::isfinite(o.rate) && o.rate >= 100.0 && o.rate <= 20000.0))
    throw InvalidParameter("--rate", o.rate, "must be in [100, 20000] Hz");
  net::LinkBenchParams p;
  p.count = o.count;
  p.rate_hz = o.rate;
  p.baseline = !o.no_baseline;
  p.realtime = !o.no_realtime;
  p.domain = to_domain_params(o.net, !o.no_realtime);
  p.link = to_link_params(o.net);
  p.network_priority = o.no_realtime ? 0 : kNetworkThreadPriority;
  const bool secure = !p.domain.security_dir.empty();
  net::LinkBenchResult insecure;
  if (secure) {
    net::LinkBenchParams ip = p;
    ip.domain.security_dir.clear();
    ip.domain.ns += "_insecure";
    ip.baseline = false;
    insecure = net::run_link_bench(ip);
  }
  const net::LinkBenchResult r = net::run_link_bench(p);

  nlohmann::json doc{{"rtt_us", us3(r.rtt)},
                     {"lost", r.lost},
                     {"rate_hz", r.rate_hz},
                     {"count", o.count},
                     {"sent", r.link.sent},
                     {"echoed", r.echoed},
                     {"superseded", r.superseded},
                     {"send_delay_us", us3(r.send_delay)},
                     {"gaps", r.link.gaps},
                     {"link_losses", r.link.link_losses},
                     {"realtime", r.realtime},
                     {"missed", r.missed},
                     {"station", r.have_station ? station_json(r.station) : nlohmann::json()}};
  if (!o.no_baseline) doc["baseline_bare_echo"] = {{"rtt_us", us3(r.baseline_rtt)}, {"lost", r.baseline_lost}};
  doc["security"] = secure;
  if (secure) {
    doc["baseline_insecure"] = {{"rtt_us", us3(insecure.rtt)},
                                {"lost", insecure.lost},
                                {"sent", insecure.link.sent},
                                {"send_delay_us", us3(insecure.send_delay)}};
    doc["rtt_p50_over_insecure"] = insecure.rtt.p50 > 0.0 ? r.rtt.p50 / insecure.rtt.p50 : 0.0;
  }
  if (o.json) {
    print_json(doc);
    return;
  }
  std::cout << fmt::format("{} commands at {} Hz over loopback (SCHED_FIFO {}):\n", r.link.sent, o.rate,
                           r.realtime ? "granted" : "not granted");
  std::cout << fmt::format("  round trip  p50 {:7.1f}  p99 {:7.1f}  max {:8.1f} us, {} lost, {} superseded\n",
                           doc["rtt_us"]["p50"].get<double>(), doc["rtt_us"]["p99"].get<double>(),
                           doc["rtt_us"]["max"].get<double>(), r.lost, r.superseded);
  std::cout << fmt::format("  command     tick -> wire p50 {:.1f} us p99 {:.1f} us\n",
                           doc["send_delay_us"]["p50"].get<double>(), doc["send_delay_us"]["p99"].get<double>());
  if (!o.no_baseline)
    std::cout << fmt::format("baseline, bare DDS echo: p50 {:7.1f}  p99 {:7.1f}  max {:8.1f} us, {} lost\n",
                             doc["baseline_bare_echo"]["rtt_us"]["p50"].get<double>(),
                             doc["baseline_bare_echo"]["rtt_us"]["p99"].get<double>(),
                             doc["baseline_bare_echo"]["rtt_us"]["max"].get<double>(), r.baseline_lost);
  if (secure)
    std::cout << fmt::format(
        "baseline, the same without DDS Security: p50 {:7.1f}  p99 {:7.1f}  max {:8.1f} us, {} "
        "lost; secure p50 is {:.2f} x it\n",
        doc["baseline_insecure"]["rtt_us"]["p50"].get<double>(),
        doc["baseline_insecure"]["rtt_us"]["p99"].get<double>(),
        doc["baseline_insecure"]["rtt_us"]["max"].get<double>(), insecure.lost,
        doc["rtt_p50_over_insecure"].get<double>());
}

const RegisterBench kBenchNet("net", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand("net", "The 1 kHz bilateral exchange between two processes over loopback DDS");
  auto o = std::make_shared<BenchNetOptions>();
  cmd->add_option("--count", o->count, "Commands to exchange")->capture_default_str();
  cmd->add_option("--rate", o->rate, "Haptic rate [Hz], 100 .. 20000")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print JSON {rtt_us: {p50, p99, max}, lost, rate_hz, ...}");
  cmd->add_flag("--no-baseline", o->no_baseline, "Skip the bare DDS echo baseline");
  cmd->add_flag("--no-realtime", o->no_realtime, "Do not ask for SCHED_FIFO");
  add_net_options(*cmd, o->net);
  add_security_options(*cmd, o->net, "master");
  cmd->callback([o] { run_bench_net(*o); });
});

}  // namespace
}  // namespace telenano::app
