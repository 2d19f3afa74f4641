#include "recorded_run.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>

#include "telenano/core/error.hpp"
#include "telenano/runtime/recorder.hpp"

namespace telenano::experiment {

// Ticks of a stack's scripted motion at its rate.
std::size_t ticks_for(double seconds, double rate) {
  return static_cast<std::size_t>(std::llround(seconds * rate)) + 1;
}

// Runs `ticks` ticks with the session recorded into out/session.tnrec.
std::vector<TraceRow> run_recorded(runtime::TeleopStack& stack, std::size_t ticks, const std::filesystem::path& out,
                                   const Progress& progress) {
  std::unique_ptr<runtime::Recorder> recorder;
  // The session lets go of the recorder before it is destroyed, also when a
  // progress report throws (a run cancelled from the GUI).
  struct Detach {
    runtime::Session& session;
    ~Detach() { session.detach_recorder(); }
  } detach{stack.session()};
  if (!out.empty()) {
    runtime::RecorderParams rp;
    rp.sample_rate = stack.config().session.rate_hz;
    rp.sample_capacity = std::size_t{1} << 16;
    recorder = std::make_unique<runtime::Recorder>(out / "session.tnrec", rp);
    recorder->start();
    stack.session().attach_recorder(*recorder);
  }
  std::vector<TraceRow> rows;
  rows.reserve(ticks);
  const std::size_t report = std::max<std::size_t>(1, ticks / 100);
  for (std::size_t i = 0; i < ticks; ++i) {
    rows.push_back(step_and_trace(stack));
    if (progress && i % report == 0) progress(static_cast<double>(i) / static_cast<double>(ticks));
  }
  if (recorder) {
    stack.session().detach_recorder();
    recorder->stop();
  }
  if (progress) progress(1.0);
  return rows;
}

void write_json(const nlohmann::json& doc, const std::filesystem::path& path) {
  std::ofstream f(path);
  if (!f) throw FileError(path.string(), "cannot be written");
  f << doc.dump(2) << '\n';
  if (!f) throw FileError(path.string(), "write failed");
}

}  // namespace telenano::experiment
