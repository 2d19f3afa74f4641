// The slave at the other end of the network, behind the same slave::Slave
// interface as the simulated AFM, so that runtime::Session runs a networked
// master unchanged: device -> controller -> RemoteSlave.
//
//   command(cmd)  publishes the StageCommand to the network thread (triple buffer);
//   step(dt)      takes the newest SlaveState the station sent (triple buffer);
//   reading()     is that state's reading.
// All three are real-time safe: noexcept, no allocation, no lock, no system
// call (the tests run them under an allocation guard and a seccomp sandbox).
// Two other threads do the DDS work:
//   - the network thread writes each new command as soon as it appears (it
//     sleeps until shortly before the next tick is due, then polls), with
//     the echo of the newest state for the station's round-trip figure;
//   - a DDS listener takes each state as it arrives, measures the round trip
//     from the echo of our command, and hands the state to step().
//
// A state the station marks `holding` (it has had no valid command for its
// link timeout) does not refresh reading(): for the controller the slave is
// then as stale as when nothing arrives. Staleness is the controller's
// business (bilateral_controller.hpp): the master station sets its
// slave_timeout to the link timeout and fades the force out before it.
//
// Setup (construction, connect(), clear_fault(), request_stop()) may block,
// allocate and throw. Not copyable, not movable.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

#include "telenano/core/spsc_ring.hpp"
#include "telenano/core/triple_buffer.hpp"
#include "telenano/net/channels.hpp"
#include "telenano/net/domain.hpp"
#include "telenano/net/link_monitor.hpp"
#include "telenano/net/messages.hpp"
#include "telenano/net/object_table.hpp"
#include "telenano/runtime/loop_stats.hpp"
#include "telenano/slave/slave.hpp"

namespace telenano::net {

struct RemoteSlaveParams {
  LinkParams link;          // nothing from the station for link.timeout: the link is lost
  double rate_hz = 1000.0;  // the haptic rate commands come at [Hz], in [100, 20000]
  double lead = 100e-6;     // the network thread starts looking this long before a command is due [s]
  double poll = 20e-6;      // and then looks this often [s], in (0, lead]
  int priority = 0;         // SCHED_FIFO priority of the network thread (0: normal scheduling)
};

// Throws InvalidParameter naming "rate_hz", "lead", "poll" or "priority" (and the link's fields).
void validate(const RemoteSlaveParams& params);

class RemoteSlave final : public slave::Slave {
 public:
  // Setup: the stream writer and reader, the request writer, the network
  // thread. Throws InvalidParameter, Error (DDS).
  RemoteSlave(Domain& domain, const RemoteSlaveParams& params);
  ~RemoteSlave() override;  // stops the network thread, removes the listener

  // Setup: blocks until the station's configuration and a first state
  // arrived; that state becomes reading(). Throws Error naming the domain,
  // the namespace and the time waited after `timeout` [s].
  const StationConfigMessage& connect(double timeout);

  void command(const control::StageCommand& cmd) noexcept override;
  const slave::SlaveStatus& step(double dt) noexcept override;
  const slave::SlaveReading& reading() const noexcept override { return reading_; }
  const slave::SlaveStatus& status() const noexcept override { return status_; }
  // Setup: asks the station to clear its latched probe fault (reliable request).
  void clear_fault() override;
  bool indentation(slave::TipIndentation& out) const noexcept override {
    if (!state_.indenting) return false;
    out = state_.indentation;
    return true;
  }

  // Setup: asks the station to end its run (reliable request).
  void request_stop();
  // Setup: tells the station this master ends its session (reliable
  // request), so neither side counts the silence that follows as a link loss.
  void release();
  // Setup, once the haptic thread has stopped calling command(): waits up to
  // `timeout` [s] until the network thread wrote the last command given (or
  // a newer one superseded it). False if it had not by then.
  bool wait_sent(double timeout) const;

  // Haptic thread: the newest state taken by step(), with the station's counters.
  const StateMessage& last_state() const noexcept { return state_; }
  // Any thread.
  const LinkMonitor& link() const noexcept { return monitor_; }
  const StationConfigMessage& station() const noexcept { return station_; }
  std::uint64_t session() const noexcept { return session_; }
  // Commands the haptic thread gave that were replaced by a newer one before
  // the network thread could send them.
  std::uint64_t superseded() const noexcept { return superseded_.load(std::memory_order_relaxed); }
  // States that arrived while the station was holding (they do not refresh reading()).
  std::uint64_t holding_states() const noexcept { return holding_states_.load(std::memory_order_relaxed); }
  // Time from command() to the write on the wire [ns], per command sent.
  const runtime::DurationHistogram& send_delay() const noexcept { return send_delay_; }
  // Setup or viewer thread (takes what arrived; allocates): the station's
  // objects as rt/<ns>/slave/objects brought them, and the count of object
  // states applied so far (it changes whenever the objects do).
  objects::Scene objects() const;
  std::uint64_t objects_changes() const;
  // Commands whose echo came back (one round trip measured each).
  std::uint64_t echoed() const noexcept { return monitor_.rtt().count(); }

 private:
  struct Outgoing {
    control::StageCommand command;
    std::uint64_t count = 0;       // 1, 2, ... per command()
    std::int64_t produced_ns = 0;  // monotonic time of command()
  };
  void on_state() noexcept;
  void run() noexcept;

  RemoteSlaveParams params_;
  Domain& domain_;
  std::uint64_t session_;
  LinkMonitor monitor_;

  // Haptic thread.
  slave::SlaveReading reading_;
  slave::SlaveStatus status_;
  StateMessage state_;
  std::uint64_t produced_ = 0;

  TripleBuffer<Outgoing> outgoing_;      // haptic thread -> network thread
  TripleBuffer<StateMessage> incoming_;  // listener -> haptic thread
  SpscRing<RequestCode> requests_{16};   // control thread -> network thread

  // Round trips: the send time of each recent command by seq (written by the
  // network thread, read by the listener).
  static constexpr std::size_t kSentWindow = 4096;
  std::array<std::atomic<std::int64_t>, kSentWindow> sent_ns_{};
  // The newest state received, for the echo in the next command.
  std::mutex echo_mutex_;
  std::uint64_t echo_seq_ = 0;
  std::int64_t echo_sent_ns_ = 0;
  std::int64_t echo_received_ns_ = 0;
  std::mutex listener_mutex_;  // serialises listener calls (DDS may use several threads)
  std::atomic<bool> have_state_{false};

  std::atomic<std::uint64_t> superseded_{0};
  std::atomic<std::uint64_t> given_{0};    // count of the newest command() (haptic thread)
  std::atomic<std::uint64_t> written_{0};  // count of the newest command written (network thread)
  std::atomic<std::uint64_t> holding_states_{0};
  runtime::DurationHistogram send_delay_;
  StationConfigMessage station_;

  std::unique_ptr<Writer<CommandMessage>> command_writer_;
  std::unique_ptr<Writer<RequestMessage>> request_writer_;
  std::unique_ptr<Reader<StationConfigMessage>> config_reader_;
  std::unique_ptr<Reader<StateMessage>> state_reader_;
  mutable std::mutex objects_mutex_;  // the objects' reader and table (viewer threads)
  std::unique_ptr<Reader<ObjectStateMessage>> objects_reader_;
  mutable ObjectTable objects_;
  std::atomic<Reader<StateMessage>*> listening_{nullptr};  // what the listener may take from
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace telenano::net
