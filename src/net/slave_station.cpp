#include "telenano/net/slave_station.hpp"

#include <sys/prctl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "station_rescans.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/realtime.hpp"
#include "telenano/net/object_table.hpp"
#include "telenano/physics/materials.hpp"

namespace telenano::net {

namespace {

std::int64_t ns_between(Clock::time_point a, Clock::time_point b) noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count();
}

const SlaveStationParams& checked(const SlaveStationParams& p) {
  validate(p.link);
  runtime::validate(p.stack.session);  // rate_hz, priority, spin_margin, cpu, duration, as for a Session
  if (!(std::isfinite(p.max_command_rate) && p.max_command_rate >= 0.0))
    throw InvalidParameter("max_command_rate", p.max_command_rate, "must be finite and >= 0 Hz");
  return p;
}

// The stage's reach in S: where the fine stage can put the undeflected tip.
CommandLimits limits_for(const SlaveStationParams& p, const slave::SimulatedAfmParameters& ap) {
  CommandLimits l;
  for (std::size_t a = 0; a < 3; ++a) {
    l.p_min[static_cast<int>(a)] = ap.stage.coarse.position[static_cast<int>(a)] + ap.stage.axes[a].travel_min;
    l.p_max[static_cast<int>(a)] = ap.stage.coarse.position[static_cast<int>(a)] + ap.stage.axes[a].travel_max;
  }
  l.max_velocity = p.max_velocity;
  l.max_actuation = p.max_actuation;
  l.max_rate_hz = p.max_command_rate > 0.0 ? p.max_command_rate : 2.0 * p.stack.session.rate_hz;
  // A burst as long as the link timeout passes (the commands a stalled
  // receive queue hands over at once); a flood is cut to the rate.
  l.burst = std::max(8.0, l.max_rate_hz * p.link.timeout);
  l.session_timeout = p.link.timeout;
  return l;
}

void store_max(std::atomic<double>& a, double v) noexcept {
  if (v > a.load(std::memory_order_relaxed)) a.store(v, std::memory_order_relaxed);
}
void store_min(std::atomic<double>& a, double v) noexcept {
  if (v < a.load(std::memory_order_relaxed)) a.store(v, std::memory_order_relaxed);
}

}  // namespace

SlaveStation::SlaveStation(Domain& domain, const SlaveStationParams& params)
    : params_(checked(params)),
      domain_(domain),
      session_(new_session_id()),
      scan_(runtime::load_stack_scan(params.stack, &format_)),
      objects_(runtime::load_stack_objects(params.stack, scan_)),
      period_(1.0 / params.stack.session.rate_hz),
      validator_(
          limits_for(params, runtime::stack_afm_parameters(params.stack, runtime::stack_start(params.stack, scan_)))),
      monitor_(params.link) {
  monitor_.count_refusals_of(domain);
  const Vec3 start = runtime::stack_start(params_.stack, scan_);
  const slave::SimulatedAfmParameters ap = runtime::stack_afm_parameters(params_.stack, start);
  afm_ = std::make_unique<slave::SimulatedAfm>(ap, scan_);
  world_ = runtime::make_stack_objects(params_.stack, objects_, scan_);
  if (world_) {
    afm_->attach_objects(world_.get());
    world_->clear_changes();
    object_versions_.assign(world_->capacity(), 1);
  }
  replica_ = runtime::ObjectReplica(world_.get());
  rescan_hold_ = std::make_unique<RescanHold>();
  // Before any master: the instrument's own hold (fine stage at rest at 0).
  held_.p_ST_ref = ap.stage.coarse.position;
  held_.hold = true;
  command_ = held_;

  const CommandLimits& l = validator_.limits();
  config_.header = make_header(kSampleFrame);
  config_.session = session_;
  config_.surface = params_.stack.surface;
  config_.surface_format = format_;
  config_.scan_xres = static_cast<std::uint32_t>(scan_.xres);
  config_.scan_yres = static_cast<std::uint32_t>(scan_.yres);
  config_.scan_xreal = scan_.xreal;
  config_.scan_yreal = scan_.yreal;
  config_.rate_hz = params_.stack.session.rate_hz;
  config_.substeps = static_cast<std::uint32_t>(ap.substeps);
  config_.link_timeout = params_.link.timeout;
  config_.range_min = l.p_min;
  config_.range_max = l.p_max;
  config_.max_speed = std::min({ap.stage.axes[0].max_speed, ap.stage.axes[1].max_speed, ap.stage.axes[2].max_speed});
  config_.max_velocity = l.max_velocity;
  config_.max_actuation = l.max_actuation;
  config_.max_force = afm_->status().max_force;
  config_.start = start;
  config_.surface_channel = params_.stack.channel;
  config_.kz = afm_->cantilever().kz();
  config_.tip_radius = ap.interaction.contact.radius;
  config_.objects = static_cast<std::uint32_t>(objects_.size());

  // Answers before the loop's first tick carry the instrument at rest.
  fill_state(to_listener_.write_buffer());
  to_listener_.publish();
  fill_state(to_network_.write_buffer());
  to_network_.publish();

  state_writer_ = std::make_unique<Writer<StateMessage>>(domain);
  config_writer_ = std::make_unique<Writer<StationConfigMessage>>(domain);
  if (params_.ros_mirrors) {
    position_writer_ = std::make_unique<Writer<PointStampedMessage>>(domain);
    wrench_writer_ = std::make_unique<Writer<WrenchStampedMessage>>(domain);
  }
  request_reader_ = std::make_unique<Reader<RequestMessage>>(domain);
  if (!config_writer_->write(config_)) throw Error("net: the station's configuration could not be published");
  // Every object once, at rest; transient-local, so a later master or viewer gets them too.
  objects_writer_ = std::make_unique<Writer<ObjectStateMessage>>(domain);
  for (const ObjectStateMessage& m : object_states(objects_, session_))
    if (!objects_writer_->write(m)) throw Error(fmt::format("net: object {} could not be published", m.id));
  if (params_.rescans) rescans_ = std::make_unique<StationRescans>(domain, ap, scan_, objects_, session_, period_);
  command_reader_ = std::make_unique<Reader<CommandMessage>>(domain, [this] { on_command(); });
  listening_.store(command_reader_.get(), std::memory_order_release);
}

SlaveStation::~SlaveStation() {
  stop();
  listening_.store(nullptr, std::memory_order_release);
  command_reader_.reset();  // waits for a listener call in progress
}

void SlaveStation::start() {
  if (loop_.active() || network_thread_.joinable()) throw Error("slave station: already running");
  const runtime::SessionParams& sp = params_.stack.session;
  runtime::RealtimeLoopParams lp;
  lp.rate_hz = sp.rate_hz;
  lp.realtime = sp.realtime;
  lp.priority = sp.priority;
  // Only a CPU named explicitly: a master on the same machine pins its own
  // haptic thread to the last CPU, and two spinning SCHED_FIFO loops on one
  // CPU would delay each other by a whole spin margin.
  lp.cpu = sp.cpu >= 0 ? sp.cpu : runtime::kNoPinning;
  // The automatic margin is the Session's for a haptic loop, less for the
  // station: its jitter never reaches a hand (the instrument advances a fixed
  // step per tick), and a master, a viewer and their network threads often
  // share the machine's cores with it.
  lp.spin_margin = sp.spin_margin == runtime::kAutoSpinMargin ? std::min(50e-6, 0.5 * period_) : sp.spin_margin;
  lp.duration = sp.duration;
  stop_.store(false, std::memory_order_relaxed);
  network_thread_ = std::thread([this] { run_network(); });
  try {
    loop_.start(lp, loop_stats_, tick_, [this]() noexcept {
      tick();
      // A stop request normally ends the loop before its next tick; this
      // catches one that came before the loop started.
      return !stop_requested_by_master_.load(std::memory_order_acquire);
    });
  } catch (...) {
    stop_.store(true, std::memory_order_release);
    network_thread_.join();
    throw;
  }
}

void SlaveStation::stop() noexcept {
  stop_.store(true, std::memory_order_release);
  loop_.request_stop();
  wait();
}

void SlaveStation::wait() noexcept {
  loop_.join();
  stop_.store(true, std::memory_order_release);  // the loop ended: so does the network thread
  if (network_thread_.joinable()) network_thread_.join();
}

void SlaveStation::fill_state(StateMessage& s) noexcept {
  const slave::SlaveStatus& st = afm_->status();
  s.reading = afm_->reading();
  s.status_flags = st.flags;
  s.fault = st.fault;
  s.max_force = st.max_force;
  s.peak_force = st.peak_force;
  s.indenting = afm_->indentation(s.indentation);
  s.holding = holding_;
  s.setpoint_age =
      have_command_ ? static_cast<double>(tick_ - last_valid_tick_) * period_ : static_cast<double>(tick_) * period_;
  const ValidatorCounts c = validator_.counts();
  s.commands_accepted = c.accepted;
  s.commands_rejected = c.rejected();
}

void SlaveStation::tick() noexcept {
  const Clock::time_point t0 = Clock::now();
  RequestCode code;
  // SimulatedAfm::clear_fault only resets three fields: safe between steps.
  while (requests_.pop(code)) {
    if (code == RequestCode::kClearFault) afm_->clear_fault();
    if (code == RequestCode::kRelease) release_pending_ = true;
  }

  if (commands_.has_new()) {
    const Applied& a = commands_.read();
    if (a.count != last_count_) {
      last_count_ = a.count;
      command_ = a.command;
      last_valid_tick_ = tick_;
      have_command_ = true;
    }
  }
  const bool hold =
      !have_command_ || static_cast<double>(tick_ - last_valid_tick_) * period_ > params_.link.timeout * (1.0 + 1e-9);
  if (hold && !holding_) {
    // Link lost: keep the setpoint where the master left it (or where a
    // rescan holds it), at rest.
    held_ = rescanning_ ? rescan_held_ : command_;
    held_.v_ST_ref.setZero();
    held_.u_S.setZero();
    held_.hold = true;
    hold_start_p_ = afm_->reading().p_ST;
    (release_pending_ ? releases_ : holds_).fetch_add(1, std::memory_order_relaxed);
    release_pending_ = false;
  } else if (!hold && holding_ &&
             holds_.load(std::memory_order_relaxed) + releases_.load(std::memory_order_relaxed) > 0) {
    resumes_.fetch_add(1, std::memory_order_relaxed);
  }
  holding_ = hold;
  stats_holding_.store(hold, std::memory_order_relaxed);
  // A rescan's hold: the setpoint in use, at rest, until the network thread
  // lets go. The states stay unmarked (`holding` is the link's): the master,
  // which asked for the rescan, holds its own side meanwhile.
  const bool rescan = rescan_hold_->wanted.load(std::memory_order_acquire);
  const bool rescan_started = rescan && !rescanning_, rescan_ended = !rescan && rescanning_;
  if (rescan_started) {
    rescan_held_ = hold ? held_ : command_;
    rescan_held_.v_ST_ref.setZero();
    rescan_held_.u_S.setZero();
    rescan_held_.hold = true;
    rescan_holds_.fetch_add(1, std::memory_order_relaxed);
  }
  rescanning_ = rescan;
  stats_rescanning_.store(rescan, std::memory_order_relaxed);

  afm_->command(rescanning_ ? rescan_held_ : hold ? held_ : command_);
  const slave::SlaveStatus& st = afm_->step(period_);
  const slave::SlaveReading& r = afm_->reading();
  if (world_) {
    // The objects that changed, to the network thread (it publishes them).
    const double t = static_cast<double>(tick_) * period_;
    for (const std::uint32_t id : world_->changes())
      if (!object_changes_.push(runtime::make_object_record(t, tick_, id, world_->object(id))))
        dropped_object_states_.fetch_add(1, std::memory_order_relaxed);
    world_->clear_changes();
  }
  if (hold && have_command_) store_max(max_hold_drift_, (r.p_ST - hold_start_p_).norm());
  store_min(fz_min_, r.f_T_S.z());
  store_max(fz_max_, r.f_T_S.z());
  rejected_by_instrument_.store(st.warnings.rejected_commands, std::memory_order_relaxed);
  stage_clamps_.store(st.warnings.stage_clamps, std::memory_order_relaxed);
  rate_limits_.store(st.warnings.rate_limits, std::memory_order_relaxed);
  fault_.store(static_cast<std::uint8_t>(st.fault), std::memory_order_relaxed);

  ++tick_;
  // After this tick's object changes were queued: the network thread then
  // has them when it sees the hold in effect.
  if (rescan_started) rescan_hold_->since.store(tick_, std::memory_order_release);
  if (rescan_ended) rescan_hold_->since.store(0, std::memory_order_release);
  fill_state(to_listener_.write_buffer());
  to_listener_.publish();
  fill_state(to_network_.write_buffer());
  to_network_.publish();
  const Clock::time_point t1 = Clock::now();
  loop_stats_[runtime::LoopComponent::kSlaveStep].record(ns_between(t0, t1));
  loop_stats_[runtime::LoopComponent::kTick].record(ns_between(t0, t1));
  loop_stats_.ticks.store(tick_, std::memory_order_relaxed);
  ticks_.store(tick_, std::memory_order_release);
}

bool SlaveStation::write_state(StateMessage& s, const CommandMessage* echo, std::int64_t received_ns) noexcept {
  std::lock_guard<std::mutex> lock(write_mutex_);
  s.header = make_header(kSampleFrame);
  s.link.session = session_;
  s.link.seq = ++state_seq_;
  s.link.sent_ns = monotonic_ns();
  if (echo != nullptr) {
    s.link.echo_seq = echo->link.seq;
    s.link.echo_sent_ns = echo->link.sent_ns;
    s.link.echo_dwell_ns = s.link.sent_ns - received_ns;
    last_answer_ns_.store(s.link.sent_ns, std::memory_order_release);
  } else {
    s.link.echo_seq = 0;
    s.link.echo_sent_ns = 0;
    s.link.echo_dwell_ns = 0;
  }
  sent_ns_[s.link.seq % kSentWindow].store(s.link.sent_ns, std::memory_order_release);
  const bool ok = state_writer_->write(s);
  monitor_.on_sent();
  return ok;
}

void SlaveStation::on_command() noexcept {
  std::lock_guard<std::mutex> lock(listener_mutex_);
  Reader<CommandMessage>* const reader = listening_.load(std::memory_order_acquire);
  if (reader == nullptr) return;
  CommandMessage m;
  while (reader->take(m)) {
    const std::int64_t now = monotonic_ns();
    const Verdict v = validator_.check(m, now);
    // The link's figures are those of the master followed, whatever became of its commands.
    if (v != Verdict::kMalformed && v != Verdict::kForeign && m.link.session == validator_.session())
      monitor_.on_receive(m.link.session, m.link.seq, now);
    if (v != Verdict::kAccepted) continue;
    if (m.link.echo_seq != 0 && m.link.echo_sent_ns != 0 &&
        sent_ns_[m.link.echo_seq % kSentWindow].exchange(0, std::memory_order_acq_rel) == m.link.echo_sent_ns)
      monitor_.on_round_trip(now - m.link.echo_sent_ns - m.link.echo_dwell_ns);
    Applied& a = commands_.write_buffer();
    a.command = m.command;
    a.count = ++applied_count_;
    commands_.publish();
    // Answer at once with the newest state: the master's round trip is then
    // the network's, not the network's plus up to a loop period.
    StateMessage s = to_listener_.read();
    (void)write_state(s, &m, now);
  }
}

void SlaveStation::run_network() noexcept {
  (void)prctl(PR_SET_TIMERSLACK, 1000UL, 0, 0, 0);
  const std::int64_t period = std::llround(period_ * 1e9);
  const std::int64_t timeout = std::llround(params_.link.timeout * 1e9);
  std::int64_t next = monotonic_ns();
  std::int64_t refusals_checked = next;
  while (!stop_.load(std::memory_order_acquire)) {
    next += period;
    std::int64_t now = monotonic_ns();
    if (next < now - period) next = now;  // fell behind: no burst to catch up
    (void)sleep_until_ns(next);
    now = monotonic_ns();
    if (to_network_.has_new()) {
      const StateMessage& s = to_network_.read();
      if (params_.ros_mirrors) {
        PointStampedMessage p;
        p.header = make_header(kSampleFrame);
        p.point = s.reading.p_ST;
        (void)position_writer_->write(p);
        WrenchStampedMessage w;
        w.header = p.header;
        w.force = s.reading.f_T_S;
        (void)wrench_writer_->write(w);
      }
      // No master answered to: keep the state stream going for viewers.
      if (now - last_answer_ns_.load(std::memory_order_acquire) > timeout) {
        StateMessage idle = s;
        (void)write_state(idle, nullptr, 0);
      }
    }
    publish_objects();
    if (rescans_) {
      rescans_->poll(*rescan_hold_, ticks_.load(std::memory_order_acquire), validator_.session(), [this] {
        publish_objects();  // the changes up to the hold's first tick
        return replica_.scene();
      });
    }
    RequestMessage r;
    while (request_reader_->take(r)) {
      if (r.code == RequestCode::kStop) {
        stop_requested_by_master_.store(true, std::memory_order_release);
        loop_.request_stop();
      }
      if (r.code == RequestCode::kClearFault) (void)requests_.push(RequestCode::kClearFault);
      // Only the master followed may end its own session.
      if (r.code == RequestCode::kRelease && r.session == validator_.session()) {
        monitor_.expect_end();
        (void)requests_.push(RequestCode::kRelease);
      }
    }
    (void)monitor_.check(now);
    // Once a second: a handshake that never completed is then counted and logged as a refusal.
    if (now - refusals_checked > 1'000'000'000) {
      refusals_checked = now;
      (void)domain_.refusals();
    }
  }
}

void SlaveStation::publish_objects() noexcept {
  runtime::ObjectRecord rec;
  while (object_changes_.pop(rec)) {
    ObjectStateMessage m;
    m.header = make_header(kSampleFrame);
    m.session = session_;
    m.id = rec.id;
    m.kind = rec.kind == 0 ? ObjectKind::kSphere : ObjectKind::kRod;
    m.mode = rec.mode;
    m.present = rec.present != 0;
    m.end0_S = runtime::to_vec3(rec.end0_S);
    m.end1_S = runtime::to_vec3(rec.end1_S);
    m.radius = rec.radius;
    m.material = physics::materials()[rec.material].name;  // a table index the world checked
    m.version = rec.id < object_versions_.size() ? ++object_versions_[rec.id] : 0;
    (void)objects_writer_->write(m);
    object_states_.fetch_add(1, std::memory_order_relaxed);
    replica_.apply(rec);
  }
}

SlaveStationStats SlaveStation::stats() const noexcept {
  SlaveStationStats s;
  s.ticks = ticks_.load(std::memory_order_acquire);
  s.missed = loop_stats_.missed.load(std::memory_order_relaxed);
  s.commands = validator_.counts();
  s.link = monitor_.snapshot();
  s.holds = holds_.load(std::memory_order_relaxed);
  s.resumes = resumes_.load(std::memory_order_relaxed);
  s.releases = releases_.load(std::memory_order_relaxed);
  s.max_hold_drift = max_hold_drift_.load(std::memory_order_relaxed);
  s.holding = stats_holding_.load(std::memory_order_relaxed);
  s.fz_min = fz_min_.load(std::memory_order_relaxed);
  s.fz_max = fz_max_.load(std::memory_order_relaxed);
  s.rejected_by_instrument = rejected_by_instrument_.load(std::memory_order_relaxed);
  s.stage_clamps = stage_clamps_.load(std::memory_order_relaxed);
  s.rate_limits = rate_limits_.load(std::memory_order_relaxed);
  s.fault = fault_.load(std::memory_order_relaxed) == 0 ? slave::SlaveFault::kNone : slave::SlaveFault::kProbeBroken;
  s.stop_requested = stop_requested_by_master_.load(std::memory_order_acquire);
  s.object_states = object_states_.load(std::memory_order_relaxed);
  s.dropped_object_states = dropped_object_states_.load(std::memory_order_relaxed);
  if (rescans_) {
    const StationRescanCounts c = rescans_->counts();
    s.rescan_requests = c.requests;
    s.rescans = c.done;
    s.rescans_failed = c.failed;
    s.rescan_held_ticks = c.held_ticks;
  }
  s.rescan_holds = rescan_holds_.load(std::memory_order_relaxed);
  s.rescanning = stats_rescanning_.load(std::memory_order_relaxed);
  return s;
}

}  // namespace telenano::net
