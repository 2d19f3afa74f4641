#include "telenano/net/command_validator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "telenano/core/error.hpp"

namespace telenano::net {

void validate(const CommandLimits& l) {
  if (!l.p_min.allFinite()) throw InvalidParameter("p_min", l.p_min.norm(), "must be finite");
  if (!l.p_max.allFinite()) throw InvalidParameter("p_max", l.p_max.norm(), "must be finite");
  for (int a = 0; a < 3; ++a)
    if (!(l.p_min[a] < l.p_max[a])) throw InvalidParameter("p_max", l.p_max[a], "must exceed p_min on every axis");
  if (!(std::isfinite(l.max_velocity) && l.max_velocity > 0.0))
    throw InvalidParameter("max_velocity", l.max_velocity, "must be finite and > 0 m/s");
  if (!(std::isfinite(l.max_actuation) && l.max_actuation > 0.0))
    throw InvalidParameter("max_actuation", l.max_actuation, "must be finite and > 0 N");
  if (!(std::isfinite(l.max_rate_hz) && l.max_rate_hz > 0.0))
    throw InvalidParameter("max_rate_hz", l.max_rate_hz, "must be finite and > 0 Hz");
  if (!(std::isfinite(l.burst) && l.burst >= 1.0)) throw InvalidParameter("burst", l.burst, "must be >= 1");
  if (!(std::isfinite(l.session_timeout) && l.session_timeout > 0.0))
    throw InvalidParameter("session_timeout", l.session_timeout, "must be finite and > 0 s");
}

const char* to_string(Verdict v) noexcept {
  switch (v) {
    case Verdict::kAccepted: return "accepted";
    case Verdict::kMalformed: return "malformed";
    case Verdict::kNonFinite: return "non-finite";
    case Verdict::kOutOfRange: return "out-of-range";
    case Verdict::kForeign: return "foreign";
    case Verdict::kStale: return "stale";
    case Verdict::kRateLimited: return "rate-limited";
  }
  return "unknown";
}

namespace {
const CommandLimits& checked(const CommandLimits& l) {
  validate(l);
  return l;
}
bool within(const Vec3& v, double limit) noexcept { return v.cwiseAbs().maxCoeff() <= limit; }
}  // namespace

CommandValidator::CommandValidator(const CommandLimits& limits)
    : limits_(checked(limits)),
      session_timeout_ns_(std::llround(limits.session_timeout * 1e9)),
      tokens_(limits.burst) {}

Verdict CommandValidator::check(const CommandMessage& m, std::int64_t now_ns) noexcept {
  const Verdict v = [&] {
    const control::StageCommand& c = m.command;
    if (std::strncmp(m.header.frame_id, kSampleFrame, kFrameIdCapacity) != 0 || m.header.nanosec >= 1000000000u ||
        m.link.session == 0 || m.link.seq == 0)
      return Verdict::kMalformed;
    if (!c.p_ST_ref.allFinite() || !c.v_ST_ref.allFinite() || !c.u_S.allFinite()) return Verdict::kNonFinite;
    if ((c.p_ST_ref.array() < limits_.p_min.array()).any() || (c.p_ST_ref.array() > limits_.p_max.array()).any() ||
        !within(c.v_ST_ref, limits_.max_velocity) || !within(c.u_S, limits_.max_actuation))
      return Verdict::kOutOfRange;
    const bool followed_alive = session_ != 0 && now_ns - last_accept_ns_ <= session_timeout_ns_;
    if (m.link.session != session_ && followed_alive) return Verdict::kForeign;
    if (m.link.session == session_ && m.link.seq <= last_seq_) return Verdict::kStale;
    // Token bucket: max_rate_hz sustained, `burst` back to back.
    if (last_refill_ns_ != 0)
      tokens_ =
          std::min(limits_.burst, tokens_ + 1e-9 * static_cast<double>(now_ns - last_refill_ns_) * limits_.max_rate_hz);
    last_refill_ns_ = now_ns;
    if (tokens_ < 1.0) return Verdict::kRateLimited;
    tokens_ -= 1.0;
    session_ = m.link.session;
    followed_.store(session_, std::memory_order_relaxed);
    last_seq_ = m.link.seq;
    last_accept_ns_ = now_ns;
    return Verdict::kAccepted;
  }();
  counts_[static_cast<std::size_t>(v)].fetch_add(1, std::memory_order_relaxed);
  return v;
}

ValidatorCounts CommandValidator::counts() const noexcept {
  auto n = [&](Verdict v) { return counts_[static_cast<std::size_t>(v)].load(std::memory_order_relaxed); };
  ValidatorCounts c;
  c.accepted = n(Verdict::kAccepted);
  c.malformed = n(Verdict::kMalformed);
  c.non_finite = n(Verdict::kNonFinite);
  c.out_of_range = n(Verdict::kOutOfRange);
  c.foreign = n(Verdict::kForeign);
  c.stale = n(Verdict::kStale);
  c.rate_limited = n(Verdict::kRateLimited);
  return c;
}

}  // namespace telenano::net
