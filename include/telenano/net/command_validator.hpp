// The slave station's check of every stage command that arrives over the
// network. The station never trusts the master: a command is applied only
// when it is well formed, finite, inside the station's own range, from the
// master the station follows, newer than the last one, and within the
// command rate; anything else is rejected (the stage keeps the last valid
// command) and counted by reason. Rate limiting of the setpoint's motion is
// the instrument's own (each axis' max_speed, slave/simulated_afm.hpp).
//
// check() is called by the station's network thread for each command as it
// arrives; it allocates nothing and takes no lock. The counters are relaxed
// atomics, readable from any thread.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

#include "telenano/core/math.hpp"
#include "telenano/net/messages.hpp"

namespace telenano::net {

struct CommandLimits {
  Vec3 p_min = Vec3::Constant(-10e-6);  // lowest accepted p_ST_ref in S [m] (the stage's reach)
  Vec3 p_max = Vec3::Constant(10e-6);   // highest accepted p_ST_ref in S [m]
  double max_velocity = 1e-2;           // largest accepted |v_ST_ref| per axis [m/s]
  double max_actuation = 100.0;         // largest accepted |u_S| per axis [N]
  double max_rate_hz = 2000.0;          // sustained commands per second accepted [Hz]
  double burst = 8.0;                   // commands accepted back to back above that rate [-], >= 1
  double session_timeout = 20e-3;       // a master silent this long may be replaced by another [s]
};

// Throws InvalidParameter naming the field ("p_min", "max_velocity", ...).
void validate(const CommandLimits& limits);

enum class Verdict : std::uint8_t {
  kAccepted = 0,
  kMalformed = 1,    // frame_id not "sample", nanosec >= 1e9, session or seq 0
  kNonFinite = 2,    // a NaN or an infinity in the setpoint, its rate or the actuation
  kOutOfRange = 3,   // setpoint outside [p_min, p_max], or |v| or |u| above its limit
  kForeign = 4,      // from another master while the followed one is alive
  kStale = 5,        // not newer than the last accepted (repeated or reordered)
  kRateLimited = 6,  // above max_rate_hz beyond the burst
};
const char* to_string(Verdict v) noexcept;

struct ValidatorCounts {
  std::uint64_t accepted = 0;
  std::uint64_t malformed = 0;
  std::uint64_t non_finite = 0;
  std::uint64_t out_of_range = 0;
  std::uint64_t foreign = 0;
  std::uint64_t stale = 0;
  std::uint64_t rate_limited = 0;
  std::uint64_t rejected() const noexcept {
    return malformed + non_finite + out_of_range + foreign + stale + rate_limited;
  }
};

class CommandValidator {
 public:
  // Throws InvalidParameter (validate()).
  explicit CommandValidator(const CommandLimits& limits);
  CommandValidator(const CommandValidator&) = delete;
  CommandValidator& operator=(const CommandValidator&) = delete;

  // Network thread: judges `m`, received at `now_ns` (the station's
  // monotonic clock [ns]), and counts the verdict. The first accepted command
  // of a master makes it the followed one.
  Verdict check(const CommandMessage& m, std::int64_t now_ns) noexcept;

  // Any thread.
  ValidatorCounts counts() const noexcept;
  // The master followed now (0: none yet).
  std::uint64_t session() const noexcept { return followed_.load(std::memory_order_relaxed); }
  const CommandLimits& limits() const noexcept { return limits_; }

 private:
  CommandLimits limits_;
  std::int64_t session_timeout_ns_ = 0;
  // Network-thread state.
  std::uint64_t session_ = 0;   // the master followed (0: none yet)
  std::uint64_t last_seq_ = 0;  // its last accepted seq
  std::int64_t last_accept_ns_ = 0;
  double tokens_ = 0.0;
  std::int64_t last_refill_ns_ = 0;
  std::array<std::atomic<std::uint64_t>, 7> counts_{};
  std::atomic<std::uint64_t> followed_{0};
};

}  // namespace telenano::net
