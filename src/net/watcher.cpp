#include "telenano/net/watcher.hpp"

#include <algorithm>

namespace telenano::net {

Watcher::Watcher(Domain& domain, const LinkParams& link) : monitor_(link) {
  monitor_.count_refusals_of(domain);
  station_reader_ = std::make_unique<Reader<StationConfigMessage>>(domain, [this] { on_configs(); });
  master_config_reader_ = std::make_unique<Reader<MasterConfigMessage>>(domain, [this] { on_configs(); });
  state_reader_ = std::make_unique<Reader<StateMessage>>(domain, [this] { on_slave_state(); });
  master_state_reader_ = std::make_unique<Reader<MasterStateMessage>>(domain, [this] { on_master_state(); });
  position_reader_ = std::make_unique<Reader<PointStampedMessage>>(domain, [this] { on_position(); });
  wrench_reader_ = std::make_unique<Reader<WrenchStampedMessage>>(domain, [this] { on_wrench(); });
  objects_reader_ = std::make_unique<Reader<ObjectStateMessage>>(domain, [this] { on_objects(); });
  ready_.store(true, std::memory_order_release);
  // Whatever arrived while the readers were being made (the configurations
  // come at once: they are transient-local).
  on_configs();
  on_slave_state();
  on_master_state();
  on_position();
  on_wrench();
  on_objects();
}

Watcher::~Watcher() {
  {
    // A handler checks ready_ under the mutex: none runs past this point.
    std::lock_guard<std::mutex> lock(mutex_);
    ready_.store(false, std::memory_order_release);
  }
  // Each reset removes its listener first, waiting for a call in progress.
  objects_reader_.reset();
  wrench_reader_.reset();
  position_reader_.reset();
  master_state_reader_.reset();
  state_reader_.reset();
  master_config_reader_.reset();
  station_reader_.reset();
}

WatchStats Watcher::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  WatchStats s = stats_;
  s.slave_stream = monitor_.snapshot();
  return s;
}

namespace {

// Every waiting message of `reader` to `on_message`, under the watcher's
// mutex, once the watcher is ready. A listener may fire while the watcher is
// built, before every reader exists: the pointer is read only once ready_
// says all of them are made.
template <class M, class F>
void drain(std::mutex& mutex, const std::atomic<bool>& ready, const std::unique_ptr<Reader<M>>& reader,
           F&& on_message) {
  std::lock_guard<std::mutex> lock(mutex);
  if (!ready.load(std::memory_order_acquire)) return;
  M m;
  while (reader->take(m)) on_message(m);
}

}  // namespace

void Watcher::on_configs() {
  drain(mutex_, ready_, station_reader_, [this](const StationConfigMessage& sc) {
    stats_.station = sc;
    stats_.have_station = true;
  });
  drain(mutex_, ready_, master_config_reader_, [this](const MasterConfigMessage& mc) {
    stats_.master = mc;
    stats_.have_master = true;
  });
}

void Watcher::on_slave_state() {
  drain(mutex_, ready_, state_reader_, [this](const StateMessage& s) {
    monitor_.on_receive(s.link.session, s.link.seq, monotonic_ns());
    if (stats_.slave_states == 0) stats_.fz_min = stats_.fz_max = s.reading.f_T_S.z();
    stats_.fz_min = std::min(stats_.fz_min, s.reading.f_T_S.z());
    stats_.fz_max = std::max(stats_.fz_max, s.reading.f_T_S.z());
    ++stats_.slave_states;
    stats_.last_state = s;
  });
}

void Watcher::on_master_state() {
  drain(mutex_, ready_, master_state_reader_, [this](const MasterStateMessage& m) {
    stats_.max_hand_force = std::max(stats_.max_hand_force, m.f_DM.norm());
    ++stats_.master_states;
    stats_.last_master = m;
  });
}

void Watcher::on_position() {
  drain(mutex_, ready_, position_reader_, [this](const PointStampedMessage& p) {
    ++stats_.tip_positions;
    stats_.last_position = p;
  });
}

void Watcher::on_objects() {
  drain(mutex_, ready_, objects_reader_, [this](const ObjectStateMessage& m) {
    ++stats_.object_states;
    stats_.objects.apply(m);
  });
}

void Watcher::on_wrench() {
  drain(mutex_, ready_, wrench_reader_, [this](const WrenchStampedMessage& w) {
    ++stats_.tip_wrenches;
    stats_.last_wrench = w;
  });
}

}  // namespace telenano::net
