// A read-only view of a running session: readers on every topic of a
// namespace, no writer at all, so a viewer never sends anything the stations
// would have to answer. The stream topics are best effort (channels.hpp): a
// slow or vanished viewer never holds a station's writer back, and any number
// of viewers may watch at once.
//
// Listeners update the figures as messages arrive; stats() copies them.
// Setup and viewer threads only, nothing real-time.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>

#include "telenano/net/channels.hpp"
#include "telenano/net/domain.hpp"
#include "telenano/net/link_monitor.hpp"
#include "telenano/net/messages.hpp"
#include "telenano/net/object_table.hpp"

namespace telenano::net {

struct WatchStats {
  std::uint64_t slave_states = 0;   // rt/<ns>/slave/state messages received
  std::uint64_t master_states = 0;  // rt/<ns>/master/state
  std::uint64_t tip_positions = 0;  // rt/<ns>/slave/tip_position (geometry_msgs/PointStamped)
  std::uint64_t tip_wrenches = 0;   // rt/<ns>/slave/tip_wrench (geometry_msgs/WrenchStamped)
  bool have_station = false;        // `station` holds the slave's configuration
  bool have_master = false;         // `master` holds the master's configuration
  StationConfigMessage station;
  MasterConfigMessage master;
  StateMessage last_state;         // newest slave state
  MasterStateMessage last_master;  // newest master state
  PointStampedMessage last_position;
  WrenchStampedMessage last_wrench;
  double fz_min = 0.0;              // most attractive Fz in the slave states seen [N]
  double fz_max = 0.0;              // most repulsive [N]
  double max_hand_force = 0.0;      // largest |f_DM| in the master states seen [N]
  LinkSnapshot slave_stream;        // the slave state stream as this viewer received it
  std::uint64_t object_states = 0;  // rt/<ns>/slave/objects messages received
  ObjectTable objects;              // the station's objects as they are now
};

class Watcher {
 public:
  // Throws Error (DDS).
  explicit Watcher(Domain& domain, const LinkParams& link = {});
  ~Watcher();
  Watcher(const Watcher&) = delete;
  Watcher& operator=(const Watcher&) = delete;

  WatchStats stats() const;

 private:
  void on_slave_state();
  void on_master_state();
  void on_position();
  void on_wrench();
  void on_configs();
  void on_objects();

  mutable std::mutex mutex_;
  WatchStats stats_;
  LinkMonitor monitor_;
  std::atomic<bool> ready_{false};  // listeners run only once every reader exists
  std::unique_ptr<Reader<StationConfigMessage>> station_reader_;
  std::unique_ptr<Reader<MasterConfigMessage>> master_config_reader_;
  std::unique_ptr<Reader<StateMessage>> state_reader_;
  std::unique_ptr<Reader<MasterStateMessage>> master_state_reader_;
  std::unique_ptr<Reader<PointStampedMessage>> position_reader_;
  std::unique_ptr<Reader<WrenchStampedMessage>> wrench_reader_;
  std::unique_ptr<Reader<ObjectStateMessage>> objects_reader_;
};

}  // namespace telenano::net
