// What the GUI's Rescan panel and view drive and show (docs/gui.md, "Rescans
// in the GUI"), whoever runs the rescans: the GUI's own session
// (runtime::SessionRescans, the scan made in this process) or `telenano
// master --gui` (net::MasterRescans, the slave station images over DDS). Each
// runs its own choreography (the operator held, the scan, the fade back);
// the GUI asks, polls once a frame and shows.
//
// Threads: every call is made on the GUI thread, which is the session's
// control thread (poll() posts to the session).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "telenano/imaging/drift_estimator.hpp"
#include "telenano/imaging/picture.hpp"
#include "telenano/runtime/session_rescans.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::gui {

// One finished rescan as the panel lists it: imaged, or refused by the
// station, or unanswered.
struct GuiRescanRecord {
  std::size_t index = 0;       // from 1, in the order they finished on their stack
  std::string reason;          // "tip", "object 3", "rectangle", "after push", "reference"
  std::string status;          // "done", a station's refusal ("out-of-range", ...), "invalid image", "timeout"
  imaging::ScanWindow window;  // imaged (asked, when not done), in S [m]
  double t_start = 0.0;        // loop time of the scan's start [s] (the station's, over DDS)
  double seconds = 0.0;        // the scan's length [s]
  std::size_t xres = 0, yres = 0;
  imaging::RescanUpdate update;  // what it changed in the picture
  // The height image the picture took, in S [m] (nullptr when not done);
  // shared, so that the list is copied without its images.
  std::shared_ptr<const surface::HeightMap> height;
  // The GUI's stack the rescan ran on (GuiApp::rescan_stack()); a rebuild
  // of the GUI's own stack starts another.
  std::size_t stack = 0;

  bool done() const noexcept { return status == "done"; }
};

// The rescan under way: the operator held for it, the scan running.
struct GuiRescanActivity {
  bool holding = false;        // the operator is held (the scan may not have started)
  bool scanning = false;       // the scan runs: `window` and `ends_at` are known
  std::string reason;          // of the rescan held for
  imaging::ScanWindow window;  // in S [m]
  double ends_at = 0.0;        // the session's loop time the scan ends at [s]
};

// The panel's line for `r`: its number, reason, and what it found or why it
// was not imaged; the stack it ran on when not `running_stack`.
std::string rescan_line(const GuiRescanRecord& r, std::size_t running_stack);

class GuiRescans {
 public:
  virtual ~GuiRescans() = default;

  // Queues a rescan of `window` (frame S [m]) for `reason`.
  virtual void request(const imaging::ScanWindow& window, const std::string& reason) = 0;
  // A square window of the settings' size around (x, y) in S [m], inside the scan.
  virtual imaging::ScanWindow window_around(double x, double y) const = 0;
  // Once a frame: the policy (after push, every N s), the choreography;
  // throws Error for what a rescan could not do (the session goes on).
  virtual void poll() = 0;
  virtual bool busy() const = 0;
  virtual GuiRescanActivity activity() const = 0;

  // How many rescans have finished, and those from `first` on (0-based)
  // appended to `out` (their `stack` left 0): the GUI keeps the list.
  virtual std::size_t count() const = 0;
  virtual void append_since(std::size_t first, std::vector<GuiRescanRecord>& out) const = 0;

  // The operator's picture as of the last poll() (the substrate and objects
  // as last imaged, the age of each cell); valid until the next poll().
  // picture().version() changes whenever it does.
  virtual const imaging::Picture& picture() const = 0;

  // The panel's fields: px, line rate, window size, fade; after every push,
  // every N s on a reference, drift compensation. Throw InvalidParameter
  // naming the field, and then keep the old ones.
  virtual runtime::RescanSettings settings() const = 0;
  virtual void set_settings(const runtime::RescanSettings& s) = 0;
  virtual runtime::RescanPolicy policy() const = 0;
  virtual void set_policy(const runtime::RescanPolicy& p) = 0;

  // The drift the reference rescans measured, as of the last poll().
  virtual const imaging::DriftEstimator& drift() const = 0;
  virtual std::size_t failed_registrations() const = 0;
};

}  // namespace telenano::gui
