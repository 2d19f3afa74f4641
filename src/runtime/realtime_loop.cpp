#include "telenano/runtime/realtime_loop.hpp"

#include <chrono>
#include <cmath>

#include "telenano/core/alloc_guard.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/realtime.hpp"
#include "telenano/runtime/periodic_loop.hpp"

namespace telenano::runtime {

RealtimeLoop::~RealtimeLoop() { stop(); }

void RealtimeLoop::start(const RealtimeLoopParams& params, LoopStats& stats, std::uint64_t ticks_before, Tick tick) {
  if (active()) throw Error("real-time loop: the thread is already running");
  if (!(std::isfinite(params.rate_hz) && params.rate_hz > 0.0))
    throw InvalidParameter("rate_hz", params.rate_hz, "must be finite and > 0 Hz");
  if (!(std::isfinite(params.spin_margin) && params.spin_margin >= 0.0))
    throw InvalidParameter("spin_margin", params.spin_margin, "must be finite and >= 0 s");
  if (!(std::isfinite(params.duration) && params.duration >= 0.0))
    throw InvalidParameter("duration", params.duration, "must be finite and >= 0 s");
  params_ = params;
  stats_ = &stats;
  ticks_before_ = ticks_before;
  tick_ = std::move(tick);
  stop_requested_.store(false, std::memory_order_relaxed);
  running_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { run(); });
}

void RealtimeLoop::request_stop() noexcept { stop_requested_.store(true, std::memory_order_release); }

void RealtimeLoop::stop() noexcept {
  request_stop();
  join();
}

void RealtimeLoop::join() noexcept {
  if (thread_.joinable()) thread_.join();
  running_.store(false, std::memory_order_release);
}

void RealtimeLoop::run() noexcept {
  if (params_.realtime) {
    realtime_granted_.store(try_make_realtime(params_.priority), std::memory_order_relaxed);
    const int cpu = params_.cpu == kLastCpu ? last_allowed_cpu() : params_.cpu;
    if (cpu >= 0 && try_pin_to_cpu(cpu)) pinned_cpu_.store(cpu, std::memory_order_relaxed);
  }
  const double period_s = 1.0 / params_.rate_hz;
  const auto period = std::chrono::nanoseconds(std::llround(period_s * 1e9));
  const auto margin = std::chrono::nanoseconds(std::llround(params_.spin_margin * 1e9));
  std::uint64_t ticks = ticks_before_;
  const AllocationGuard guard;
  run_periodic(
      period, margin, *stats_, [this] { return !stop_requested_.load(std::memory_order_acquire); },
      [&]() noexcept {
        const bool more = tick_();
        allocations_.store(guard.count(), std::memory_order_relaxed);
        ++ticks;
        // Half a period of slack: the tick that reaches the duration is the last.
        if (params_.duration > 0.0 && static_cast<double>(ticks) * period_s >= params_.duration - 0.5 * period_s)
          return false;
        return more;
      });
  running_.store(false, std::memory_order_release);
}

}  // namespace telenano::runtime
