// The master's side of the rescans over DDS (docs/net.md, "Rescans"): the
// operator's picture (imaging::Picture: the station's scan, read here from
// its spec, and its objects at the start), and the choreography of each
// rescan on the master's session:
//   1. the operator is held (SessionCommandCode::kPause: the controller's
//      clutch, the stage command held, no force on the hand);
//   2. once the hold is in effect, the request goes to the station, which
//      holds its stage, images the window and answers when the scan is over;
//   3. the image goes into the picture (its spheres found, paired with the
//      known ones), and the release (kResume with `fade`) fades the hand's
//      force back in, the controller re-indexed on the held setpoint.
// A refused request or one unanswered within the scan's length plus
// `timeout` is released all the same, and noted as such.
//
// The force fade is the master's: the hand's force comes from the master's
// controller; the station only holds its stage at rest and sends states.
//
// Rescans are asked for programmatically (request()), after every push
// (once nothing has moved for `quiet`) and every `every` seconds on a
// reference feature.
//
// Drift (docs/net.md, "Rescans"): the reference rescans measure it
// (runtime::DriftTracker, as in process) and with `compensate_drift` the
// estimate is fed forward to the master's session, which shifts the stage
// commands the station gets. The station knows nothing of it: its rescans
// image its stage frame, where the sample lies shifted by its true drift D.
// So the master sends each window shifted by its feed-forward d at the
// request (the window in S less d) and adds d back to the image's window
// and heights: the picture stays in S, and a reference rescan shows the
// residual drift D - d, with d the shift its window was sent with. poll() runs on the session's control and viewer
// thread (it posts to the session and reads its snapshot); request() and
// the read-outs may be called from any thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "telenano/imaging/picture.hpp"
#include "telenano/net/channels.hpp"
#include "telenano/net/remote_slave.hpp"
#include "telenano/runtime/drift_tracker.hpp"
#include "telenano/runtime/session.hpp"

namespace telenano::net {

struct MasterRescanParams {
  std::uint32_t px = 64;          // pixels per row [-], 8 .. 512 (the station's bound)
  double line_rate = 8.0;         // [Hz]
  double size = 300e-9;           // window side [m] around a point
  double fade = 0.3;              // the hand's force fades back in over this after the hold [s], >= 0
  double timeout = 10.0;          // wait this long past the scan's length for the image [s]
  bool after_push = false;        // rescan where objects moved, once nothing has moved for `quiet`
  double quiet = 0.5;             // [s] of the master's loop time
  double every = 0.0;             // [s], > 0: rescan `reference` this often
  Vec3 reference = Vec3::Zero();  // in S [m]
  // Feed the drift the reference rescans measure forward to the master's
  // session (needs `every`); measured in any case when `every` > 0.
  bool compensate_drift = false;
  imaging::DriftEstimatorParameters estimator;
  imaging::PictureParameters picture;
};

// Throws InvalidParameter naming "rescan.px", "rescan.line_rate", ...,
// "--compensate-drift" (without `every`)
void validate(const MasterRescanParams& p);

// The station's scan read on this side: its spec (or `local`, a copy of
// it), its channel; `format` gets the format's name when given. Throws what
// reading throws, and Error naming both when its size in pixels or metres
// is not the station's.
surface::HeightMap load_station_scan(const StationConfigMessage& station, const std::string& local,
                                     std::string* format = nullptr);

// One rescan as the master saw it.
struct MasterRescan {
  std::size_t index = 0;  // from 1
  std::uint64_t id = 0;   // the request's
  std::string reason;
  std::string status;          // "done", a refusal's reason ("out-of-range", ...), "invalid image", "timeout"
  imaging::ScanWindow window;  // imaged (asked, when not done), in S [m]
  Vec3 shift = Vec3::Zero();   // the feed-forward the window was sent less of [m]
  double requested_t = 0.0;    // master loop time of the request [s]
  double held_s = 0.0;         // how long the operator was held [s]
  double t_start = 0.0;        // station loop time of the scan's start [s]
  double seconds = 0.0;        // the scan's length [s]
  std::uint32_t xres = 0, yres = 0;
  imaging::RescanUpdate update;  // what it changed in the master's picture
  // The height image the picture took, in S [m] (nullptr when not done);
  // shared, so that copies of the list do not copy the images.
  std::shared_ptr<const surface::HeightMap> height;
};

// The rescan the operator is held for.
struct MasterRescanInFlight {
  std::string reason;
  imaging::ScanWindow window;  // asked, in S [m]
  bool scanning = false;       // asked of the station (else the hold is not in effect yet)
  double ends_at = 0.0;        // the master's loop time the station's scan should end at [s]
};

class MasterRescans {
 public:
  // `scan`: the station's scan (as its configuration names it); `scene`: its
  // objects at the start. Throws InvalidParameter, Error (DDS).
  MasterRescans(Domain& domain, RemoteSlave& remote, const surface::HeightMap& scan, const objects::Scene& scene,
                const MasterRescanParams& params);

  // Any thread: queues a rescan of `window` (frame S [m]); returns its id.
  std::uint64_t request(const imaging::ScanWindow& window, std::string reason);
  // The params' square window around (x, y) in S [m], inside the scan.
  imaging::ScanWindow window_around(double x, double y, double size = 0.0) const;

  // The session's control thread: one step with its newest snapshot.
  void poll(runtime::Session& session, const runtime::SessionSnapshot& s);

  const MasterRescanParams& params() const noexcept { return params_; }
  // The polling thread: the params from its next poll() on (an operator's
  // px, size, line rate, fade and policy); the next reference rescan comes
  // `every` after then, another reference point starts the drift's
  // measurements over and compensation turned off sends the session a zero
  // feed-forward. The estimator's parameters stay those it was made with.
  // Throws as validate() does, and then keeps the old params.
  void set_params(const MasterRescanParams& params);

  // Any thread: copies.
  std::vector<MasterRescan> rescans() const;
  std::size_t count() const;                                        // rescans().size(), without the copy
  std::vector<MasterRescan> rescans_from(std::size_t first) const;  // rescans() from `first` (0-based) on
  imaging::Picture picture() const;
  // The picture when its version() is not `version` (a copy only then).
  std::optional<imaging::Picture> picture_unless(std::size_t version) const;
  bool busy() const;
  std::optional<MasterRescanInFlight> in_flight() const;
  std::uint64_t foreign_results() const;  // results for another master or request, ignored
  // The drift the reference rescans measured (a copy), and those that could not be registered.
  imaging::DriftEstimator drift() const;
  std::size_t failed_registrations() const;

 private:
  enum class State { kIdle, kPausing, kWaiting, kReleasing };
  struct Pending {
    std::uint64_t id = 0;
    imaging::ScanWindow window;
    std::string reason;
  };
  void follow_objects(double t);
  void finish(const runtime::SessionSnapshot& s, MasterRescan r);
  void measure_drift(const surface::HeightMap& height, double mid, const Vec3& shift, double now);
  void set_in_flight(std::optional<MasterRescanInFlight> f);

  RemoteSlave& remote_;
  MasterRescanParams params_;
  double xreal_ = 0.0, yreal_ = 0.0;  // the scan's size [m]
  Writer<RescanRequestMessage> requests_;
  Reader<RescanResultMessage> results_;

  mutable std::mutex mutex_;  // what other threads read or add
  std::deque<Pending> queue_;
  std::vector<MasterRescan> done_;
  imaging::Picture picture_;
  std::uint64_t next_id_ = 0;
  std::uint64_t foreign_ = 0;
  std::optional<MasterRescanInFlight> in_flight_;

  // Control thread.
  std::atomic<State> state_{State::kIdle};  // busy() reads it from any thread
  Pending current_;
  Vec3 current_shift_ = Vec3::Zero();                    // the feed-forward current_ was sent less of [m]
  runtime::DriftTracker drift_;                          // under mutex_ (read from any thread)
  std::optional<runtime::SessionCommand> feed_forward_;  // the last one sent, or to be sent
  bool feed_forward_posted_ = false;
  std::uint64_t hold_tick_ = 0;
  double requested_t_ = 0.0, deadline_ = 0.0;
  double next_reference_ = 0.0;
  bool reschedule_ = false;         // set_params(): the next reference from the next poll's time
  bool zero_feed_forward_ = false;  // set_params() turned compensation off
  std::uint64_t objects_seen_ = 0;  // the remote's object change count last followed
  objects::Scene counted_;          // the objects where their motion was last counted
  bool moved_ = false;
  double last_motion_ = 0.0;
  Vec3 box_min_ = Vec3::Zero(), box_max_ = Vec3::Zero();
};

}  // namespace telenano::net
