// Helpers for the real-time haptic thread (Linux).
//
// On the 2-core VMs this project runs on, clock_nanosleep alone misses 1 kHz
// deadlines by 0.1-0.9 ms at p99 (the wake-up latency of a virtual CPU);
// sleeping until a margin before the deadline and spinning the rest brings the
// p99 period error under a microsecond at 1 kHz with a 200 us margin.
// Spinning the whole period under SCHED_FIFO is avoided: the kernel's RT
// throttling (sched_rt_runtime_us, 95 % of each second) would then stall the
// thread for ~50 ms every second.
#pragma once

#include <chrono>
#include <cstdint>

namespace telenano {

// The clock of every loop timestamp: CLOCK_MONOTONIC on Linux.
using Clock = std::chrono::steady_clock;

// Tries to give the calling thread SCHED_FIFO at `priority` (1-99). Returns
// false, changing nothing, when not permitted (not root, no CAP_SYS_NICE, RT
// budget zero). Not real-time safe itself; call once at thread start.
bool try_make_realtime(int priority) noexcept;

// The highest-numbered CPU the calling thread may run on (its affinity mask),
// or -1 when the mask cannot be read. Not real-time safe; call at setup.
int last_allowed_cpu() noexcept;

// Pins the calling thread to `cpu` so that it is never migrated (a migration
// costs the tick a cold cache). Returns false, changing nothing, when `cpu` is
// not in the thread's affinity mask. Not real-time safe; call at thread start.
bool try_pin_to_cpu(int cpu) noexcept;

// Locks the process's current and future pages in memory so that the loop
// cannot take a page fault on a swapped-out page. Returns false when not
// permitted. Not real-time safe; call once at setup.
bool try_lock_memory() noexcept;

// Sleeps until `t_ns` on CLOCK_MONOTONIC [ns] (absolute clock_nanosleep; a
// signal's EINTR sleeps on). Returns 0 once the time is reached (at once when
// it has passed), or the error clock_nanosleep gave for a time it refuses
// (EINVAL for a negative one) without sleeping: a bad time never hangs the
// caller. Real-time safe: no allocation, no lock, one system call.
int sleep_until_ns(std::int64_t t_ns) noexcept;

// Blocks until `deadline`: sleeps (absolute clock_nanosleep) until
// `deadline - spin_margin`, then spins. Returns immediately when the deadline
// has passed. Real-time safe: no allocation, no lock, no exception.
void sleep_until_then_spin(Clock::time_point deadline, std::chrono::nanoseconds spin_margin) noexcept;

}  // namespace telenano
