// The bilateral exchange timed as `telenano bench net` times it, over
// loopback between two processes: it forks the slave station itself (before
// any DDS entity exists in this process), then runs the master station here:
// scripted approach-retract -> controller -> RemoteSlave -> DDS -> slave
// station (simulated AFM) -> DDS -> RemoteSlave, `count` commands at
// `rate_hz`. A command's round trip is its write to the arrival of the state
// that echoes it, less the station's hold time (its answer in the listener).
// With `baseline`, first the same message types echoed by a bare DDS
// listener in the child (no station, no loops): what Cyclone DDS and the
// loopback cost by themselves, on the namespace "<ns>_baseline".
//
// Setup code: forks, blocks for the run's length, throws Error when the
// child or DDS fails.
#pragma once

#include <cstdint>

#include "telenano/net/domain.hpp"
#include "telenano/net/link_monitor.hpp"
#include "telenano/runtime/loop_stats.hpp"

namespace telenano::net {

struct LinkBenchParams {
  std::uint64_t count = 10000;  // commands to exchange, in [100, 1e7]
  double rate_hz = 1000.0;      // [Hz], in [100, 20000]
  bool baseline = true;
  bool realtime = true;                   // SCHED_FIFO for both stations' loops
  DomainParams domain;                    // both processes' (the DDS thread priority included); with
                                          // security_dir, the master's enclave is domain.enclave
  std::string station_enclave = "slave";  // the station's enclave, with security_dir
  LinkParams link;
  int network_priority = 0;  // the master's network thread under SCHED_FIFO (0: normal scheduling)
};

// The slave station's own figures, reported by the child once it stopped.
struct LinkBenchStation {
  double rtt_p50 = 0.0, rtt_p99 = 0.0, rtt_max = 0.0;  // its states' round trips [s]
  std::uint64_t received = 0;
  std::uint64_t lost = 0;
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;
  bool realtime = false;
  std::uint64_t missed = 0;
  runtime::DurationSummary tick;  // the station loop's tick [ns]
};

struct LinkBenchResult {
  runtime::DurationSummary rtt;         // commands' round trips [ns]
  runtime::DurationSummary send_delay;  // tick -> wire of each command [ns]
  LinkSnapshot link;                    // the master's side
  std::uint64_t echoed = 0;             // commands whose echo came back
  std::uint64_t superseded = 0;         // commands replaced by a newer one before they were written
  std::uint64_t lost = 0;               // commands written whose echo never came
  double rate_hz = 0.0;                 // echoes per second of loop time [Hz]
  bool realtime = false;                // the master's loop got SCHED_FIFO
  std::uint64_t missed = 0;             // the master loop's missed deadlines
  bool have_station = false;            // the child reported
  LinkBenchStation station;
  // With LinkBenchParams::baseline:
  runtime::DurationSummary baseline_rtt;  // [ns]
  std::uint64_t baseline_lost = 0;
};

// Throws InvalidParameter naming "count", "rate_hz" or the domain's field.
void validate(const LinkBenchParams& p);
// Validates, then runs the bench.
LinkBenchResult run_link_bench(const LinkBenchParams& p);

}  // namespace telenano::net
