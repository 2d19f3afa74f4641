// The paper's experiments as the GUI runs them: the experiment module's
// runners (experiment::Runner, handed in by the app through
// GuiOptions::experiments), one at a time on a background thread that the
// GUI thread polls once a frame, and their summary values as the panel
// shows them.
//
// Threads: a Runner's run() is called on the runner's thread; it must not
// touch the GUI's GL context or ImGui (a runner that renders makes its own
// headless context). Everything else here is the GUI thread's.
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>

#include "telenano/experiment/runners.hpp"

namespace telenano::gui {

// Where a run writes unless told otherwise: telenano-experiments/NAME,
// relative to the working directory (as `telenano experiment --out` takes it).
std::string default_experiment_out(const std::string& name);

// "-80.7 nN", "9.33 nm", "1234": the value with the SI prefix that puts
// its mantissa in [1, 1000) (p to G), three significant digits.
std::string format_quantity(const experiment::Quantity& q);

// One experiment at a time on a background thread. The GUI thread calls
// start(), then poll() every frame; poll() joins the thread once the run is
// over. The progress function it passes a run throws
// experiment::RunCancelled once cancel() is called. The destructor cancels
// a run still going and joins it.
class GuiExperimentRunner {
 public:
  enum class State { kIdle, kRunning, kFinished, kFailed, kCancelled };

  GuiExperimentRunner() = default;
  ~GuiExperimentRunner();
  GuiExperimentRunner(const GuiExperimentRunner&) = delete;
  GuiExperimentRunner& operator=(const GuiExperimentRunner&) = delete;

  // Starts `runner` on the thread; false (and nothing started) while a run
  // is still going.
  bool start(const experiment::Runner& runner, const std::filesystem::path& config, const std::filesystem::path& out);
  // Asks the run to stop at its next progress report.
  void cancel() noexcept { cancel_.store(true, std::memory_order_relaxed); }
  // The state, after joining the thread if the run has ended. GUI thread.
  State poll();

  State state() const noexcept { return state_; }
  bool running() const noexcept { return state_ == State::kRunning; }
  double progress() const noexcept { return progress_.load(std::memory_order_relaxed); }  // [0, 1]
  const std::string& name() const noexcept { return name_; }                              // of the last run started
  // The last finished run's outcome (finished only).
  const std::optional<experiment::RunOutcome>& outcome() const noexcept { return outcome_; }
  // Why the last run failed (failed only), naming the experiment.
  const std::string& error() const noexcept { return error_; }

 private:
  std::thread thread_;
  std::atomic<double> progress_{0.0};
  std::atomic<bool> cancel_{false};
  std::atomic<bool> done_{false};  // set by the thread last (release): its results below are complete
  State state_ = State::kIdle;
  std::string name_;
  // Written by the thread before done_, read by the GUI thread after it.
  std::optional<experiment::RunOutcome> result_;
  std::string thread_error_;
  bool thread_cancelled_ = false;
  // The GUI thread's copies.
  std::optional<experiment::RunOutcome> outcome_;
  std::string error_;
};

}  // namespace telenano::gui
