// Local rescans in a session: the slave images a window of its world as it
// is now, and the operator's picture (imaging/picture.hpp) takes the new
// image (docs/imaging.md, "Local rescans").
//
// On a real instrument the stage leaves the task to scan; here the scan runs
// on its own copy of the stage (slave/raster_scan.hpp) while the session
// holds the operator (RescanDriver), as long as the scan takes in loop time,
// and then gives the force back gradually. The world a rescan images is the
// one the control thread keeps (the scan, the objects from the session's
// feed), shifted by the stage's drift since the start: the sample has moved
// under the stage, which is what makes every picture go stale.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "telenano/imaging/picture.hpp"
#include "telenano/imaging/tip_shape.hpp"
#include "telenano/imaging/world_image.hpp"
#include "telenano/objects/scene.hpp"
#include "telenano/runtime/session.hpp"
#include "telenano/slave/raster_scan.hpp"
#include "telenano/slave/simulated_afm.hpp"

namespace telenano::runtime {

struct RescanSettings {
  std::size_t px = 64;              // pixels per side [-], >= 8
  double line_rate = 8.0;           // [Hz]: 64 lines in 8 s, a quick local look
  double size = 300e-9;             // window side [m], > 0: a pushed 25 nm sphere and its path
  double fade = 0.3;                // the hand's force fades back in over this after the hold [s], >= 0
  slave::ScanParameters scan;       // mode, setpoint, loops (line_rate above wins)
  imaging::TipShapeParameters tip;  // 10 nm, 20 deg
  imaging::PictureParameters picture;
};

struct Rescan {
  std::size_t index = 0;              // from 1
  std::string reason;                 // "tip", "object 3", "rectangle", "after push", "reference"
  imaging::ScanWindow window;         // frame S as the stage saw it [m]
  double t_start = 0.0;               // loop time [s]
  double seconds = 0.0;               // the scan's length [s]
  Vec3 drift = Vec3::Zero();          // the drift the feed-forward had not taken out when it started [m]
  slave::ScanResult result;           // its channels
  surface::HeightMap height;          // what the picture took: the mean of the z sensor's trace and retrace
  std::vector<std::uint8_t> tracked;  // per pixel of `height`: 1 where a line followed the surface
  imaging::RescanUpdate update;
};

// The height image a picture takes from a rescan: the mean of the z
// sensor's trace and retrace, whose lags (the z loop's, the x servo's) are
// equal and opposite. Where one line's error channel shows the tip off the
// surface (parachuting after a tall feature, or a landing not yet done at a
// fast line rate), the other line's height; where both do, the lower one,
// and `tracked` (when given: 1 per pixel where a line followed) has 0 there.
surface::HeightMap rescan_height(const slave::ScanResult& result, std::vector<std::uint8_t>* tracked = nullptr);

// A square window of side `size` [m] centred on (x, y) in S [m], moved
// inside a scan of xreal x yreal [m] (and cut to it when larger).
imaging::ScanWindow window_around(double x, double y, double size, double xreal, double yreal);

class Rescanner {
 public:
  // `scan` and `scene`: the session's start (the picture's first state).
  // Throws InvalidParameter naming "rescan.px", "rescan.line_rate",
  // "rescan.size" or "rescan.fade".
  Rescanner(const slave::SimulatedAfmParameters& instrument, const surface::HeightMap& scan,
            const objects::Scene& scene, const RescanSettings& settings = {});

  const RescanSettings& settings() const noexcept { return settings_; }
  // New settings for the rescans to come (an operator's px, size, line rate);
  // the picture keeps the parameters it was made with. Throws as the
  // constructor does, and then keeps the old settings.
  void set_settings(const RescanSettings& settings);
  const imaging::Picture& picture() const noexcept { return picture_; }
  imaging::Picture& picture() noexcept { return picture_; }
  const std::vector<Rescan>& rescans() const noexcept { return rescans_; }
  // The raster of the rescans from now on: px per side (8 .. 1024), line
  // rate [Hz] > 0 (a station takes each request's own). Throws as the constructor.
  void set_raster(std::size_t px, double line_rate);

  // A square window of `size` (0: settings' size) centred on (x, y) in S
  // [m], moved inside the scan (and cut to it when larger).
  imaging::ScanWindow window_around(double x, double y, double size = 0.0) const;
  // The sample's drift at loop time t [s]: the stage's constant rates, as it
  // integrates them (slave/piezo_stage.hpp) [m].
  Vec3 drift_at(double t) const noexcept;
  // The drift the session feeds forward (SessionCommandCode::kDriftFeedForward):
  // d(t) = d_ref + v (t - t_ref). Windows are then on the sample, and the
  // scan sees the drift the feed-forward has not taken out.
  void set_compensation(const Vec3& d_ref, const Vec3& v, double t_ref) noexcept;
  Vec3 compensation_at(double t) const noexcept;

  // Images `window` of the world (the substrate the slave touches and the
  // objects now) at loop time t and updates the picture. Not real-time.
  const Rescan& rescan(const surface::HeightMap& substrate, const objects::Scene& world,
                       const imaging::ScanWindow& window, double t, std::string reason);

 private:
  slave::SimulatedAfmParameters instrument_;
  RescanSettings settings_;
  imaging::Picture picture_;
  std::vector<Rescan> rescans_;
  Vec3 comp_d_ = Vec3::Zero(), comp_v_ = Vec3::Zero();
  double comp_t_ = 0.0;
};

// Runs rescans inside a live session from the control thread's loop:
// request() queues one; poll() holds the operator (SessionCommandCode::kPause),
// once the hold is in effect images the window, waits until the scan's
// length has passed on the session's clock and releases with the fade.
// Calls happen on the session's control thread.
class RescanDriver {
 public:
  RescanDriver(Session& session, Rescanner& rescanner) : session_(session), rescanner_(rescanner) {}

  void request(const imaging::ScanWindow& window, std::string reason);
  bool busy() const noexcept { return state_ != State::kIdle || !queue_.empty(); }
  // One step of the choreography with the world as the control thread has
  // it; returns the rescan that just finished imaging, or nullptr.
  const Rescan* poll(const surface::HeightMap& substrate, const objects::Scene& world);

  struct Request {
    imaging::ScanWindow window;
    std::string reason;
  };
  // The requests not started yet, taken out of the queue (a session that
  // ended runs them on its last world, with no one to hold).
  std::vector<Request> take_pending();

 private:
  enum class State { kIdle, kHolding, kScanning };
  Session& session_;
  Rescanner& rescanner_;
  std::vector<Request> queue_;
  State state_ = State::kIdle;
  std::uint64_t hold_tick_ = 0;  // the tick the hold was asked at
  double release_at_ = 0.0;      // loop time [s]
};

}  // namespace telenano::runtime
