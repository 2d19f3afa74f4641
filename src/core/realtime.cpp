#include "telenano/core/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>

namespace telenano {
namespace {

inline void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

}  // namespace

bool try_make_realtime(int priority) noexcept {
  if (priority < 1) priority = 1;
  if (priority > 99) priority = 99;
  sched_param param{};
  param.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
}

int last_allowed_cpu() noexcept {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (pthread_getaffinity_np(pthread_self(), sizeof(set), &set) != 0) return -1;
  for (int cpu = CPU_SETSIZE - 1; cpu >= 0; --cpu)
    if (CPU_ISSET(cpu, &set)) return cpu;
  return -1;
}

bool try_pin_to_cpu(int cpu) noexcept {
  if (cpu < 0 || cpu >= CPU_SETSIZE) return false;
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (pthread_getaffinity_np(pthread_self(), sizeof(allowed), &allowed) != 0 || !CPU_ISSET(cpu, &allowed)) return false;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  return pthread_setaffinity_np(pthread_self(), sizeof(one), &one) == 0;
}

bool try_lock_memory() noexcept { return mlockall(MCL_CURRENT | MCL_FUTURE) == 0; }

int sleep_until_ns(std::int64_t t_ns) noexcept {
  const timespec ts{static_cast<time_t>(t_ns / 1'000'000'000), static_cast<long>(t_ns % 1'000'000'000)};
  // clock_nanosleep returns the error number itself (errno is not set).
  int rc = 0;
  while ((rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr)) == EINTR) {
  }
  return rc;
}

void sleep_until_then_spin(Clock::time_point deadline, std::chrono::nanoseconds spin_margin) noexcept {
  static_assert(Clock::is_steady);  // Clock is CLOCK_MONOTONIC, the clock sleep_until_ns sleeps on
  const auto wake = deadline - spin_margin;
  // The spin below ends on time whatever the sleep returned.
  if (Clock::now() < wake)
    (void)sleep_until_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(wake.time_since_epoch()).count());
  while (Clock::now() < deadline) cpu_relax();
}

}  // namespace telenano
