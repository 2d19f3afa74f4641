// `telenano bench loop --rate HZ --seconds S [--json]`: the whole haptic tick
// (scripted device -> bilateral controller -> simulated AFM on the synthetic
// Fig. 5 surface -> device) run by the Session's real-time thread for S
// seconds at HZ, with its period error, missed deadlines and tick time.
// Baseline in the same run: the same loop with a sleep-only wait
// (clock_nanosleep to the deadline, no spin), which is what the spin buys.
// Both runs use the Session's defaults otherwise: SCHED_FIFO when allowed and
// the thread pinned to the last CPU.
// Goals on this machine: at 1 kHz p99 period error <= 100 us; at 10 kHz
// p99 <= 50 us and p99 tick <= 20 us.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "loop_stats_json.hpp"
#include "telenano/core/error.hpp"
#include "telenano/runtime/loop_bench.hpp"

namespace telenano::app {
namespace {

struct LoopChoices {
  double rate = 1000.0;
  double seconds = 5.0;
  double spin_margin_us = -1.0;  // < 0: the Session's automatic margin
  int cpu = runtime::kLastCpu;
  bool realtime = true;
};

runtime::LoopBenchResult run_loop(const LoopChoices& k, bool sleep_only) {
  runtime::LoopBenchParams p;
  p.rate_hz = k.rate;
  p.seconds = k.seconds;
  p.spin_margin = k.spin_margin_us < 0.0 ? runtime::kAutoSpinMargin : k.spin_margin_us * 1e-6;
  p.cpu = k.cpu;
  p.realtime = k.realtime;
  p.sleep_only = sleep_only;
  return runtime::run_loop_bench(p);
}

void run_bench_loop(const LoopChoices& k, bool json, bool baseline) {
  const double rate = k.rate, seconds = k.seconds;
  if (!(seconds > 0.0 && seconds <= 3600.0)) throw InvalidParameter("--seconds", seconds, "must be in (0, 3600] s");
  if (!(k.spin_margin_us < 0.0 || k.spin_margin_us * 1e-6 <= 1.0 / rate))
    throw InvalidParameter("--spin-margin", k.spin_margin_us, "must be at most one period [us]");
  const runtime::LoopBenchResult r = run_loop(k, false);
  runtime::LoopBenchResult b;
  if (baseline) b = run_loop(k, true);
  using runtime::LoopComponent;
  const nlohmann::json period_error_us = percentiles_us(r[LoopComponent::kPeriodError]);
  const nlohmann::json tick_us = percentiles_us(r[LoopComponent::kTick]);
  const nlohmann::json components = components_us(r.components);
  const double spin_margin_us = r.spin_margin * 1e6;
  if (json) {
    nlohmann::json doc{
        {"rate_hz", rate},
        {"seconds", seconds},
        {"ticks", r.ticks},
        {"period_error_us",
         {{"p50", period_error_us["p50"]}, {"p99", period_error_us["p99"]}, {"max", period_error_us["max"]}}},
        {"missed", r.missed},
        {"tick_us", {{"p50", tick_us["p50"]}, {"p99", tick_us["p99"]}, {"max", tick_us["max"]}}},
        {"components_us", components},
        {"realtime", r.realtime},
        {"cpu", r.cpu},
        {"spin_margin_us", spin_margin_us}};
    if (baseline)
      doc["baseline_sleep_only"] = {{"period_error_us", percentiles_us(b[LoopComponent::kPeriodError])},
                                    {"missed", b.missed},
                                    {"tick_us", percentiles_us(b[LoopComponent::kTick])}};
    print_json(doc);
    return;
  }
  auto line = [](const char* name, const nlohmann::json& j) {
    return fmt::format("  {:<14} p50 {:8.2f}  p99 {:8.2f}  max {:9.2f} us\n", name, j["p50"].get<double>(),
                       j["p99"].get<double>(), j["max"].get<double>());
  };
  std::string out =
      fmt::format("haptic loop at {} Hz for {} s ({} ticks, SCHED_FIFO {}, {}, spin margin {:.0f} us):\n", rate,
                  seconds, r.ticks, r.realtime ? "granted" : "not granted",
                  r.cpu >= 0 ? fmt::format("on CPU {}", r.cpu) : std::string("not pinned"), spin_margin_us);
  out += line("period error", period_error_us);
  out += line("tick", tick_us);
  for (const auto& [name, j] : components.items())
    if (name != "tick" && name != "period_error") out += line(name.c_str(), j);
  out += fmt::format("  missed deadlines: {}\n", r.missed);
  if (baseline) {
    out += "baseline, sleep-only wait (no spin):\n";
    out += line("period error", percentiles_us(b[LoopComponent::kPeriodError]));
    out += fmt::format("  missed deadlines: {}\n", b.missed);
  }
  std::cout << out;
}

const RegisterBench kBenchLoop("loop", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand("loop", "The whole haptic tick with the simulated slave, on the real-time thread");
  struct Opts {
    LoopChoices k;
    bool json = false;
    bool no_baseline = false;
    bool no_realtime = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("--rate", o->k.rate, "Haptic rate [Hz], 100 .. 20000")->capture_default_str();
  cmd->add_option("--seconds", o->k.seconds, "Loop time [s]")->capture_default_str();
  cmd->add_option("--spin-margin", o->k.spin_margin_us,
                  "Spin this long before each deadline [us] (default: min(200, half the period))");
  cmd->add_option("--cpu", o->k.cpu, "Pin the haptic thread to this CPU (-1: no pinning; default: the last CPU)");
  cmd->add_flag("--json", o->json,
                "Print JSON {rate_hz, period_error_us: {p50, p99, max}, missed, tick_us: {p50, p99}, ...}");
  cmd->add_flag("--no-baseline", o->no_baseline, "Skip the sleep-only baseline run");
  cmd->add_flag("--no-realtime", o->no_realtime, "Do not ask for SCHED_FIFO");
  cmd->callback([o] {
    o->k.realtime = !o->no_realtime;
    run_bench_loop(o->k, o->json, !o->no_baseline);
  });
});

}  // namespace
}  // namespace telenano::app
