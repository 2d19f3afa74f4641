// The operator's site as a network station: the haptic device and the
// bilateral controller of a runtime::StackConfig, a RemoteSlave in place of
// the simulated AFM, and the unchanged runtime::Session that runs them.
//
// Construction connects to the slave station first (its configuration and a
// first state), then fits the controller to it:
//   - stage range and speed = what the station accepts (so a healthy master
//     never sends a command the station must reject);
//   - slave_timeout = the link timeout (default 20 ms): past it the watchdog
//     disengages, the force is zero and the stage is held;
//   - slave_fade: the force fades linearly to zero over the end of that
//     window, so the hand does not feel a step when the link goes quiet;
//   - re-engagement after a link loss follows the controller's rules:
//     with the deadman required, release and press it again; without, as soon
//     as states arrive again; either way re-indexed on the held setpoint.
// The passivity controller is on unless the configuration switches it off.
//
// A publisher thread sends the session's newest snapshot to viewers at
// `state_rate_hz` (it is then the session's viewer-thread reader; turn it
// off when a GUI reads latest()), and drives the rescans when there are
// (unless a GUI does: MasterStationParams::poll_rescans).
//
// Setup only (the haptic tick is the Session's). Not copyable.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "telenano/control/bilateral_controller.hpp"
#include "telenano/master/haptic_device.hpp"
#include "telenano/net/channels.hpp"
#include "telenano/net/domain.hpp"
#include "telenano/net/master_rescans.hpp"
#include "telenano/net/remote_slave.hpp"
#include "telenano/runtime/session.hpp"
#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::net {

struct MasterStationParams {
  // Device, spec, motion, scaling, architecture, passivity, deadman, session
  // (rate_hz, realtime, duration, stop_when_device_finishes). The surface and
  // instrument fields belong to the slave station and are not used.
  runtime::StackConfig stack;
  RemoteSlaveParams remote;       // link timeout, network thread; rate_hz is taken from stack.session
  double fade = 15e-3;            // force fade before the link timeout [s], in [0, link.timeout]
  double connect_timeout = 10.0;  // wait this long for the slave station [s]
  bool publish_state = true;      // MasterState for viewers
  double state_rate_hz = 100.0;   // its rate [Hz], in [1, 1000]
  // Rescans over DDS (master_rescans.hpp): the picture is built from the
  // station's scan (read from its spec, or `local_scan`) and its objects at
  // the start, and the publisher thread drives them (it is then the
  // session's control thread: no GUI may post to the session or read it),
  // unless `poll_rescans` is off: then whoever is the session's control
  // thread polls rescans() (`master --gui`: the GUI's thread, once a frame).
  bool rescans = false;
  bool poll_rescans = true;
  MasterRescanParams rescan;
  std::string local_scan;
};

class MasterStation {
 public:
  // Opens the device, connects to the station (Error naming the domain and
  // namespace when none answers), builds the controller and the session and
  // publishes the master's configuration. Throws InvalidParameter, Error.
  MasterStation(Domain& domain, const MasterStationParams& params);
  ~MasterStation();  // stops the session and the publisher, closes the device
  MasterStation(const MasterStation&) = delete;
  MasterStation& operator=(const MasterStation&) = delete;

  // Setup: starts the haptic thread (and the publisher).
  void start();
  // Setup: stops both and tells the station the session ended (so the
  // silence that follows is no link loss). Safe to call twice.
  void stop() noexcept;
  // Setup: blocks until the session ends by itself (duration, the device
  // finished) or stop(); then as stop().
  void wait() noexcept;

  runtime::Session& session() noexcept { return *session_; }
  RemoteSlave& remote() noexcept { return *remote_; }
  master::HapticDevice& device() noexcept { return *device_; }
  control::BilateralController& controller() noexcept { return *controller_; }
  const StationConfigMessage& station() const noexcept { return station_; }
  const MasterStationParams& params() const noexcept { return params_; }
  // Any thread: queues a rescan of `window` (frame S [m]) for `reason`;
  // returns its id. Throws Error when the station was made without rescans.
  std::uint64_t request_rescan(const imaging::ScanWindow& window, const std::string& reason);
  // The rescans (nullptr without them).
  MasterRescans* rescans() noexcept { return rescans_.get(); }

 private:
  void run_publisher() noexcept;
  bool polls_rescans() const noexcept { return rescans_ != nullptr && params_.poll_rescans; }
  void end() noexcept;
  void wait_for_objects() const;

  MasterStationParams params_;
  Domain& domain_;
  std::unique_ptr<master::HapticDevice> device_;
  std::unique_ptr<RemoteSlave> remote_;
  StationConfigMessage station_;
  std::unique_ptr<surface::HeightMap> scan_;          // the station's scan, for fixtures and rescans
  std::unique_ptr<control::SurfaceHeights> heights_;  // the height hold's view of it
  std::unique_ptr<control::BilateralController> controller_;
  std::unique_ptr<runtime::Session> session_;
  std::unique_ptr<MasterRescans> rescans_;
  std::unique_ptr<Writer<MasterStateMessage>> state_writer_;
  std::unique_ptr<Writer<MasterConfigMessage>> config_writer_;
  std::thread publisher_;
  std::atomic<bool> stop_publisher_{false};
  bool started_ = false;
  bool released_ = false;
};

}  // namespace telenano::net
