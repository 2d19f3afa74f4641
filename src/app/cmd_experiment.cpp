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
#include "telenano/experiment/named_run.hpp"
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

void run_experiment(const ExperimentOptions& o) {
  const experiment::ExperimentConfig base = experiment::default_config(o.name);
  const experiment::ExperimentConfig cfg = o.config.empty() ? base : experiment::load_config(o.config, base);
  const std::filesystem::path out = o.out;
  // The viewer's context only for the row that times it.
  const experiment::NamedRun r =
      experiment::run_named(o.name, cfg, out, progress_bar(o.name),
                            o.name == "loop-times" ? graphics_frame_timer(cfg) : experiment::FrameTimer{});
  const nlohmann::json& doc = r.summary;
  if (o.json) {
    print_json(doc);
  } else {
    std::cout << r.text;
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
