#include "telenano/net/remote_slave.hpp"

#include <sys/prctl.h>

#include <chrono>
#include <cmath>
#include <thread>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/core/realtime.hpp"

namespace telenano::net {

void validate(const RemoteSlaveParams& p) {
  validate(p.link);
  if (!(std::isfinite(p.rate_hz) && p.rate_hz >= 100.0 && p.rate_hz <= 20000.0))
    throw InvalidParameter("rate_hz", p.rate_hz, "must be in [100, 20000] Hz");
  if (!(std::isfinite(p.lead) && p.lead > 0.0 && p.lead < 1.0 / p.rate_hz))
    throw InvalidParameter("lead", p.lead, "must be in (0, 1/rate_hz) s");
  if (!(std::isfinite(p.poll) && p.poll > 0.0 && p.poll <= p.lead))
    throw InvalidParameter("poll", p.poll, "must be in (0, lead] s");
  if (p.priority < 0 || p.priority > 99)
    throw InvalidParameter("priority", static_cast<double>(p.priority), "must be in [0, 99] (0: normal scheduling)");
}

namespace {

const RemoteSlaveParams& checked(const RemoteSlaveParams& p) {
  validate(p);
  return p;
}

bool finite(const control::StageCommand& c) noexcept {
  return c.p_ST_ref.allFinite() && c.v_ST_ref.allFinite() && c.u_S.allFinite();
}

}  // namespace

RemoteSlave::RemoteSlave(Domain& domain, const RemoteSlaveParams& params)
    : params_(checked(params)), domain_(domain), session_(new_session_id()), monitor_(params.link) {
  status_.fault = slave::SlaveFault::kNone;
  monitor_.count_refusals_of(domain);
  command_writer_ = std::make_unique<Writer<CommandMessage>>(domain);
  request_writer_ = std::make_unique<Writer<RequestMessage>>(domain);
  config_reader_ = std::make_unique<Reader<StationConfigMessage>>(domain);
  objects_reader_ = std::make_unique<Reader<ObjectStateMessage>>(domain);
  state_reader_ = std::make_unique<Reader<StateMessage>>(domain, [this] { on_state(); });
  listening_.store(state_reader_.get(), std::memory_order_release);
  thread_ = std::thread([this] { run(); });
}

RemoteSlave::~RemoteSlave() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  listening_.store(nullptr, std::memory_order_release);
  state_reader_.reset();  // waits for a listener call in progress
}

objects::Scene RemoteSlave::objects() const {
  std::lock_guard<std::mutex> lock(objects_mutex_);
  ObjectStateMessage m;
  while (objects_reader_->take(m)) objects_.apply(m);
  return objects_.scene();
}

std::uint64_t RemoteSlave::objects_changes() const {
  std::lock_guard<std::mutex> lock(objects_mutex_);
  ObjectStateMessage m;
  while (objects_reader_->take(m)) objects_.apply(m);
  return objects_.changes();
}

const StationConfigMessage& RemoteSlave::connect(double timeout) {
  if (!(std::isfinite(timeout) && timeout > 0.0)) throw InvalidParameter("connect_timeout", timeout, "must be > 0 s");
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  bool have_config = false;
  while (std::chrono::steady_clock::now() < until) {
    StationConfigMessage c;
    while (config_reader_->take(c)) {
      station_ = c;
      have_config = true;
    }
    if (have_config && have_state_.load(std::memory_order_acquire)) {
      // The haptic thread is not running yet: this thread may read the buffer once.
      state_ = incoming_.read();
      reading_ = state_.reading;
      status_.flags = state_.status_flags;
      status_.fault = state_.fault;
      status_.max_force = state_.max_force;
      status_.peak_force = state_.peak_force;
      return station_;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  // A secure station refuses a master without the lab's keys in silence:
  // say so when this master has none, or when a secure one heard nothing.
  const char* hint = domain_.secure()
                         ? "; with --security: is the station's enclave from the same keystore's CA?"
                         : "; a station run with --security answers only a master with its keystore's keys";
  throw Error(fmt::format("net: no slave station answered on DDS domain {} namespace \"{}\" within {} s ({}{})",
                          domain_.params().domain_id, domain_.params().ns, timeout,
                          have_config ? "its configuration came, no state" : "not even its configuration",
                          have_config ? "" : hint));
}

void RemoteSlave::command(const control::StageCommand& cmd) noexcept {
  if (!finite(cmd)) {
    ++status_.warnings.rejected_commands;
    status_.flags |= slave::status_flags::kCommandRejected;
    return;
  }
  Outgoing& o = outgoing_.write_buffer();
  o.command = cmd;
  o.count = ++produced_;
  o.produced_ns = monotonic_ns();
  outgoing_.publish();
  given_.store(produced_, std::memory_order_release);
}

const slave::SlaveStatus& RemoteSlave::step(double dt) noexcept {
  if (!(std::isfinite(dt) && dt > 0.0)) {
    ++status_.warnings.bad_time_steps;
    status_.flags |= slave::status_flags::kBadTimeStep;
    return status_;
  }
  if (incoming_.has_new()) {
    state_ = incoming_.read();
    // The station's own status; this side adds only what it refused itself.
    status_.flags = state_.status_flags;
    status_.fault = state_.fault;
    status_.max_force = state_.max_force;
    status_.peak_force = state_.peak_force;
    if (!state_.holding) reading_ = state_.reading;
  }
  return status_;
}

void RemoteSlave::clear_fault() {
  if (!requests_.push(RequestCode::kClearFault)) throw Error("net: request queue full (clear fault)");
}

void RemoteSlave::request_stop() {
  if (!requests_.push(RequestCode::kStop)) throw Error("net: request queue full (stop)");
}

void RemoteSlave::release() {
  monitor_.expect_end();
  if (!requests_.push(RequestCode::kRelease)) throw Error("net: request queue full (release)");
}

bool RemoteSlave::wait_sent(double timeout) const {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (written_.load(std::memory_order_acquire) < given_.load(std::memory_order_acquire)) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

void RemoteSlave::on_state() noexcept {
  std::lock_guard<std::mutex> lock(listener_mutex_);
  Reader<StateMessage>* const reader = listening_.load(std::memory_order_acquire);
  if (reader == nullptr) return;  // constructing or destroying: the samples wait
  StateMessage* next = &incoming_.write_buffer();
  while (reader->take(*next)) {
    const StateMessage& s = *next;
    const std::int64_t now = monotonic_ns();
    monitor_.on_receive(s.link.session, s.link.seq, now);
    // A round trip only for the echo of a command this run sent (another
    // master's echo, or one from before a restart, does not match).
    if (s.link.echo_seq != 0 &&
        sent_ns_[s.link.echo_seq % kSentWindow].exchange(0, std::memory_order_acq_rel) == s.link.echo_sent_ns &&
        s.link.echo_sent_ns != 0)
      monitor_.on_round_trip(now - s.link.echo_sent_ns - s.link.echo_dwell_ns);
    {
      std::lock_guard<std::mutex> echo(echo_mutex_);
      echo_seq_ = s.link.seq;
      echo_sent_ns_ = s.link.sent_ns;
      echo_received_ns_ = now;
    }
    if (s.holding) holding_states_.fetch_add(1, std::memory_order_relaxed);
    incoming_.publish();
    have_state_.store(true, std::memory_order_release);
    next = &incoming_.write_buffer();
  }
}

void RemoteSlave::run() noexcept {
  // Timer slack 1 us (the default 50 us would blur the polling schedule).
  (void)prctl(PR_SET_TIMERSLACK, 1000UL, 0, 0, 0);
  if (params_.priority > 0) (void)try_make_realtime(params_.priority);
  const std::int64_t period = std::llround(1e9 / params_.rate_hz);
  const std::int64_t lead = std::llround(params_.lead * 1e9);
  const std::int64_t poll = std::llround(params_.poll * 1e9);
  std::uint64_t seq = 0;  // of the command stream
  std::uint64_t request_seq = 0;
  std::uint64_t last_count = 0;
  std::int64_t last_produced = 0;
  CommandMessage m;
  m.link.session = session_;
  for (;;) {
    // Read before the requests below, so that a request made before the
    // stop (release, stop the station) is still written.
    const bool stopping = stop_.load(std::memory_order_acquire);
    if (outgoing_.has_new()) {
      const Outgoing& o = outgoing_.read();
      if (o.count > last_count + 1) superseded_.fetch_add(o.count - last_count - 1, std::memory_order_relaxed);
      last_count = o.count;
      last_produced = o.produced_ns;
      m.header = make_header(kSampleFrame);
      m.command = o.command;
      m.link.seq = ++seq;
      {
        std::lock_guard<std::mutex> echo(echo_mutex_);
        m.link.echo_seq = echo_seq_;
        m.link.echo_sent_ns = echo_sent_ns_;
        m.link.sent_ns = monotonic_ns();
        m.link.echo_dwell_ns = echo_seq_ != 0 ? m.link.sent_ns - echo_received_ns_ : 0;
      }
      sent_ns_[seq % kSentWindow].store(m.link.sent_ns, std::memory_order_release);
      (void)command_writer_->write(m);
      monitor_.on_sent();
      send_delay_.record(m.link.sent_ns - o.produced_ns);
      written_.store(last_count, std::memory_order_release);
    }
    RequestCode code;
    while (requests_.pop(code)) {
      RequestMessage r;
      r.header = make_header(kSampleFrame);
      r.session = session_;
      r.seq = ++request_seq;
      r.code = code;
      (void)request_writer_->write(r);
    }
    if (stopping) break;
    const std::int64_t now = monotonic_ns();
    (void)monitor_.check(now);
    // Sleep until shortly before the next command is due, then poll; with
    // no commands coming (before the session starts, after it ends) wake
    // every millisecond for the requests and the link check.
    const std::int64_t due = last_produced + period;
    if (last_produced != 0 && now < due - lead) {
      (void)sleep_until_ns(due - lead);
    } else if (last_produced != 0 && now < due + period) {
      (void)sleep_until_ns(now + poll);
    } else {
      (void)sleep_until_ns(now + 1000000);
    }
  }
}

}  // namespace telenano::net
