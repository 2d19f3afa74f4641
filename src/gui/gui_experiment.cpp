#include "telenano/gui/gui_experiment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace telenano::gui {

std::string default_experiment_out(const std::string& name) { return "telenano-experiments/" + name; }

std::string format_quantity(const experiment::Quantity& q) {
  if (q.unit.empty()) return fmt::format("{:.0f}", q.value);
  static constexpr std::array<const char*, 7> kPrefix{"p", "n", "\u00b5", "m", "", "k", "M"};
  const double a = std::abs(q.value);
  int k = 0;  // the power of 1000
  if (a > 0.0 && std::isfinite(a)) k = static_cast<int>(std::floor(std::log10(a) / 3.0));
  k = std::clamp(k, -4, 2);
  const double m = q.value / std::pow(1000.0, k);
  // Three significant digits: 80.7, 9.33, 123.
  const int decimals = std::abs(m) >= 100.0 ? 0 : std::abs(m) >= 10.0 ? 1 : 2;
  return fmt::format("{:.{}f} {}{}", m, decimals, kPrefix[static_cast<std::size_t>(k + 4)], q.unit);
}

GuiExperimentRunner::~GuiExperimentRunner() {
  cancel();
  if (thread_.joinable()) thread_.join();
}

bool GuiExperimentRunner::start(const experiment::Runner& runner, const std::filesystem::path& config,
                                const std::filesystem::path& out) {
  if (poll() == State::kRunning) return false;
  name_ = runner.name;
  progress_.store(0.0, std::memory_order_relaxed);
  cancel_.store(false, std::memory_order_relaxed);
  done_.store(false, std::memory_order_relaxed);
  result_.reset();
  thread_error_.clear();
  thread_cancelled_ = false;
  outcome_.reset();
  error_.clear();
  state_ = State::kRunning;
  thread_ = std::thread([this, run = runner.run, config, out] {
    const std::function<void(double)> progress = [this](double f) {
      progress_.store(std::clamp(f, 0.0, 1.0), std::memory_order_relaxed);
      if (cancel_.load(std::memory_order_relaxed)) throw experiment::RunCancelled{};
    };
    try {
      if (!run) throw std::runtime_error("no runner");
      result_ = run(config, out, progress, cancel_);
    } catch (const experiment::RunCancelled&) {
      thread_cancelled_ = true;
    } catch (const std::exception& e) {
      // Bad configuration, unwritable folder, or no headless GL for a runner
      // that renders: the message goes to the GUI, which keeps running.
      thread_error_ = fmt::format("experiment {}: {}", name_, e.what());
    }
    done_.store(true, std::memory_order_release);
  });
  return true;
}

GuiExperimentRunner::State GuiExperimentRunner::poll() {
  if (state_ != State::kRunning || !done_.load(std::memory_order_acquire)) return state_;
  thread_.join();
  if (thread_cancelled_) {
    state_ = State::kCancelled;
  } else if (!thread_error_.empty()) {
    error_ = std::move(thread_error_);
    state_ = State::kFailed;
  } else {
    outcome_ = std::move(result_);
    state_ = State::kFinished;
  }
  return state_;
}

}  // namespace telenano::gui
