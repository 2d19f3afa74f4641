// The checks of the rescan messages (docs/net.md, "Rescans"). The station
// judges every request before it holds its stage for one: well formed,
// finite, the window inside the scan, a raster it can take in a bounded
// time, from the master it follows, newer than the last, and not while its
// queue is full. The master judges every image before its picture takes it.
// Anything else is refused and counted by reason; nothing throws.
//
// Network threads only (not real-time: the counters are relaxed atomics,
// readable from any thread).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "telenano/imaging/world_image.hpp"
#include "telenano/net/messages.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::net {

struct RescanLimits {
  double scan_xreal = 0.0;        // the scan's size in S: a window must lie inside [0, xreal] x [0, yreal] [m]
  double scan_yreal = 0.0;        // [m]
  std::uint32_t px_min = 8;       // pixels per row, as runtime::Rescanner takes them [-]
  std::uint32_t px_max = 512;     // and per column (the image: 1 MB at most)
  double line_rate_max = 1000.0;  // [Hz]: the z loop's 10 kHz samples, 10 per pixel at 512 px, need <= 2 lines/ms
  double max_seconds = 600.0;     // the longest hold a rescan may ask for [s]
  std::size_t queue = 4;          // requests waiting at most [-]
};

// Throws InvalidParameter naming the field.
void validate(const RescanLimits& limits);

enum class RescanVerdict : std::uint8_t {
  kDone = 0,        // accepted (a result: imaged)
  kMalformed = 1,   // frame_id not "sample", nanosec >= 1e9, session or id 0
  kNonFinite = 2,   // a NaN or an infinity in the window or the line rate
  kOutOfRange = 3,  // window not inside the scan or not > 0, px or rows outside [px_min, px_max],
                    // line rate not in (0, line_rate_max], the scan longer than max_seconds
  kForeign = 4,     // from another master than the one the station follows
  kStale = 5,       // not newer than the last request of that master
  kBusy = 6,        // the queue is full
  kFailed = 7,      // the scan itself failed (a result only)
};
const char* to_string(RescanVerdict v) noexcept;

struct RescanCounts {
  std::uint64_t accepted = 0;
  std::uint64_t malformed = 0;
  std::uint64_t non_finite = 0;
  std::uint64_t out_of_range = 0;
  std::uint64_t foreign = 0;
  std::uint64_t stale = 0;
  std::uint64_t busy = 0;
  std::uint64_t refused() const noexcept { return malformed + non_finite + out_of_range + foreign + stale + busy; }
};

// The rows runtime::Rescanner takes for `px` columns over a width x height window.
std::uint32_t rescan_rows(std::uint32_t px, double width, double height) noexcept;
// Its length [s]: the landing line and one per row at `line_rate` [Hz].
double rescan_seconds(std::uint32_t px, double width, double height, double line_rate) noexcept;

class RescanValidator {
 public:
  explicit RescanValidator(const RescanLimits& limits);  // throws InvalidParameter
  RescanValidator(const RescanValidator&) = delete;
  RescanValidator& operator=(const RescanValidator&) = delete;

  // Judges `m` and counts the verdict. `followed`: the master the station
  // follows (0: none yet, any may ask); `waiting`: requests queued now.
  RescanVerdict check(const RescanRequestMessage& m, std::uint64_t followed, std::size_t waiting) noexcept;
  RescanCounts counts() const noexcept;
  const RescanLimits& limits() const noexcept { return limits_; }

 private:
  RescanLimits limits_;
  std::uint64_t session_ = 0;  // the last accepted request's master
  std::uint64_t last_id_ = 0;  // and its id
  std::array<std::atomic<std::uint64_t>, 7> counts_{};
};

// A result an image can be taken from: done, its window finite, > 0 and
// inside xreal x yreal [m], xres x yres in [8, 1024] px with as many
// heights, none infinite and some finite (NaN: none there). False for
// anything else (a refusal included).
bool valid_rescan_image(const RescanResultMessage& m, double xreal, double yreal) noexcept;
// Its window and its image (valid_rescan_image first).
imaging::ScanWindow rescan_window(const RescanResultMessage& m) noexcept;
// A NaN height (the tip had lost the surface there) is given the image's
// lowest and a 0 in `tracked` (when given: one flag per pixel).
surface::HeightMap rescan_image(const RescanResultMessage& m, std::vector<std::uint8_t>* tracked = nullptr);

}  // namespace telenano::net
