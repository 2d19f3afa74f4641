#include "telenano/experiment/loop_times.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "telenano/core/error.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::experiment {

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// One TipInteraction::step per call along an approach from 5 nm above the
// start point to 5 nm into it and back, on the configured surface.
std::vector<double> time_force_calculation(const runtime::StackConfig& sc, std::size_t calls) {
  runtime::StackConfig c = sc;
  c.device = "scripted";
  runtime::TeleopStack stack(c);
  const slave::TipInteraction& ti = stack.afm().interaction();
  const surface::HeightMap& map = stack.scan();
  slave::TipInteractionState state;
  const Vec3 start = stack.start();
  std::vector<double> out;
  out.reserve(calls);
  for (std::size_t i = 0; i < calls; ++i) {
    const double phase = static_cast<double>(i) / static_cast<double>(calls);
    const double dz = 5e-9 - 10e-9 * (phase < 0.5 ? 2 * phase : 2 - 2 * phase);
    const Vec3 b(start.x(), start.y(), start.z() + dz);
    const auto t0 = std::chrono::steady_clock::now();
    ti.step(map, b, Vec3::Zero(), state);
    const auto t1 = std::chrono::steady_clock::now();
    out.push_back(std::chrono::duration<double>(t1 - t0).count());
  }
  return out;
}

void write_outputs(const LoopTimesResult& r, const ExperimentConfig& config, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  std::ofstream md(out / "table.md");
  if (!md) throw FileError((out / "table.md").string(), "cannot be written");
  md << "| loop | paper | here, median | here, p99 | measured |\n|---|---|---|---|---|\n";
  auto fmt_s = [](double s) {
    if (s == 0.0) return std::string("-");
    if (s >= 1e-3) return fmt::format("{:.2f} ms", 1e3 * s);
    return fmt::format("{:.2f} us", 1e6 * s);
  };
  nlohmann::json rows = nlohmann::json::array();
  for (const LoopTimeRow& row : r.rows) {
    md << "| " << row.name << " | " << fmt_s(row.paper_s) << " | " << fmt_s(row.p50_s) << " | " << fmt_s(row.p99_s)
       << " | " << row.note << " |\n";
    rows.push_back(
        {{"name", row.name}, {"paper_s", row.paper_s}, {"p50_s", row.p50_s}, {"p99_s", row.p99_s}, {"note", row.note}});
  }
  md << fmt::format("\nHaptic thread SCHED_FIFO: {}; missed deadlines: {}. Configuration: {}.\n",
                    r.realtime ? "granted" : "not granted", r.missed, config.source);
  if (!md) throw FileError((out / "table.md").string(), "write failed");
  std::ofstream js(out / "summary.json");
  js << nlohmann::json{{"rows", rows}, {"realtime", r.realtime}, {"missed", r.missed}, {"config", config.source}}.dump(
            2)
     << '\n';
  if (!js) throw FileError((out / "summary.json").string(), "write failed");
}

}  // namespace

LoopTimesResult run_loop_times(const ExperimentConfig& config, const LoopTimesParams& params,
                               const std::filesystem::path& out) {
  if (!(params.haptic_seconds > 0.0)) throw InvalidParameter("haptic_seconds", params.haptic_seconds, "must be > 0 s");
  LoopTimesResult r;

  // Haptic loop: the Session's real-time thread, the whole pipeline.
  runtime::StackConfig sc = config.stack;
  sc.device = "scripted";
  runtime::approach_retract_for(sc, params.haptic_seconds);
  {
    runtime::TeleopStack stack(sc);
    runtime::Session& s = stack.session();
    s.start();
    s.wait();
    const runtime::LoopStats& st = s.stats();
    const double period = s.period();
    using runtime::LoopComponent;
    // The loop's period: nominal plus the error, as the time between tick starts.
    r.rows.push_back(
        {"haptic loop", 1e-3, period + 1e-9 * st[LoopComponent::kPeriodError].percentile(0.5),
         period + 1e-9 * st[LoopComponent::kPeriodError].percentile(0.99),
         fmt::format("time between tick starts at {} Hz (nominal + the period error)", sc.session.rate_hz)});
    r.rows.push_back(
        {"haptic tick", 0.0, 1e-9 * st[LoopComponent::kTick].percentile(0.5),
         1e-9 * st[LoopComponent::kTick].percentile(0.99),
         fmt::format("device, controller, {} slave substeps, publish", stack.afm().parameters().substeps)});
    r.realtime = s.realtime_granted();
    r.missed = st.missed.load();
  }

  // Graphics loop.
  if (params.graphics) {
    const std::vector<double> frames = params.graphics(params.frames);
    r.rows.push_back({"graphics loop", 31.5e-3, quantile(frames, 0.5), quantile(frames, 0.99),
                      "one 3-D frame of a 200 x 200 scan with the deformation patch upload (offscreen)"});
  }

  // Force calculation.
  const std::vector<double> force = time_force_calculation(sc, params.force_calls);
  r.rows.push_back({"force calculation", 6e-6, quantile(force, 0.5), quantile(force, 0.99),
                    "closest point to the tip sphere + MD/vdW equilibrium, one evaluation"});

  if (!out.empty()) write_outputs(r, config, out);
  return r;
}

}  // namespace telenano::experiment
