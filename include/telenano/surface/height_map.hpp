// Height maps: one channel of a scan (topography, phase, current...) on a
// regular grid, with its real size, units and metadata.
//
// Frame S (docs/notation-surface.md): x along columns left to right as
// Gwyddion displays the image, y upward in that image (bottom row to top row),
// z = the channel's value (height upward for topography). Origin at the
// bottom-left corner of the scanned area: x in [0, xreal], y in [0, yreal].
// Data are stored top-first (row 0 = top row as Gwyddion shows it), row-major.
// Pixel (r, c) has its centre at x = (c + 0.5) dx, y = (yres - r - 0.5) dy.
// The offsets xoff, yoff are Gwyddion's (top-left corner, y downward) and are
// kept as metadata only: they are not applied to S.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "telenano/surface/sample_storage.hpp"

namespace telenano::surface {

// One sample [z_unit]. float32, as AFM controllers and Gwyddion's .gsf store
// them: its 24-bit mantissa resolves 0.06 pm on a 1 um relief, far below any
// AFM's noise, and it halves the memory and bandwidth of a 4096 x 4096 scan
// (64 MiB) for the readers, the haptic loop's samples and the renderer.
// Arithmetic on samples is done in double; only storage is float.
using Sample = float;
// IEEE-754 binary32: a double beyond its range rounds to +-inf on storing,
// which the readers then treat like a NaN in the file.
static_assert(std::numeric_limits<Sample>::is_iec559);

// The samples of a channel, top row first, row-major.
using HeightData = std::vector<Sample, detail::SampleAllocator<Sample>>;

// Largest pixel count a reader accepts (2^28 samples = 1 GiB of float32):
// above it a header is taken as damaged rather than allocated.
inline constexpr std::size_t kMaxPixels = std::size_t{1} << 28;

// One channel. A plain value type: copyable, movable; nothing here is
// real-time safe except the noexcept accessors.
struct HeightMap {
  int id = 0;                 // channel id as the file numbers it (Gwyddion's /ID/data)
  std::string title;          // channel title, e.g. "Height" (bytes as in the file, see docs/formats.md)
  std::size_t xres = 0;       // columns [px]
  std::size_t yres = 0;       // rows [px]
  double xreal = 0.0;         // width of the scanned area [xy_unit]
  double yreal = 0.0;         // height of the scanned area [xy_unit]
  double xoff = 0.0;          // Gwyddion's x offset of the top-left corner [xy_unit]
  double yoff = 0.0;          // Gwyddion's y offset of the top-left corner, y downward [xy_unit]
  std::string xy_unit = "m";  // lateral unit, base SI ("m") after reading
  std::string z_unit = "m";   // value unit, base SI where one exists ("m", "A", "V", "deg")
  std::vector<std::pair<std::string, std::string>> metadata;  // (key, value) as read
  HeightData data;                                            // yres * xres values [z_unit], top row first

  // Pixel width and height [xy_unit]. Real-time safe.
  double dx() const noexcept { return xreal / static_cast<double>(xres); }
  double dy() const noexcept { return yreal / static_cast<double>(yres); }

  // Value at row r (from the top), column c [z_unit]; no bounds check. Real-time safe.
  double at(std::size_t r, std::size_t c) const noexcept { return data[r * xres + c]; }
  Sample& at(std::size_t r, std::size_t c) noexcept { return data[r * xres + c]; }
  // Stores v [z_unit] at row r, column c, rounded to the nearest float. Real-time safe.
  void set(std::size_t r, std::size_t c, double v) noexcept { data[r * xres + c] = static_cast<Sample>(v); }

  // Centre of column c / row r in frame S [xy_unit]. Real-time safe.
  double x_of_col(std::size_t c) const noexcept { return (static_cast<double>(c) + 0.5) * dx(); }
  double y_of_row(std::size_t r) const noexcept { return (static_cast<double>(yres - r) - 0.5) * dy(); }

  // Smallest and largest finite value [z_unit]; (0, 0) for an empty map.
  std::pair<double, double> z_range() const noexcept;

  // Checks the invariants (xres, yres >= 1, data.size() == xres*yres, real
  // sizes finite and > 0, offsets finite) and throws InvalidParameter naming
  // `what` and the field otherwise.
  void validate(std::string_view what) const;
};

// A map of xres x yres zeros over xreal x yreal [m], z in metres.
// Throws InvalidParameter for zero or absurd sizes.
HeightMap make_height_map(std::size_t xres, std::size_t yres, double xreal, double yreal);

// What a reader returns: the format's name and every channel in file order.
struct SurfaceFile {
  std::string format;               // short name: "gwy", "gsf", "nanoscope", "sxm", "ascii", "png", "synthetic"
  std::vector<HeightMap> channels;  // at least one after a successful read

  // The channel with this id; throws InvalidParameter ("channel") if absent.
  const HeightMap& channel(int id) const;

  // A file of this one channel, as the single-channel formats read.
  static SurfaceFile of_one(std::string_view format, HeightMap channel);
};

// Replaces NaN and infinite samples by the mean of the finite ones (Gwyddion
// masks them; the haptic loop cannot touch a NaN). Records the count in the
// metadata key "telenano:non_finite_replaced". Throws FormatError naming
// `file` when no sample is finite. Returns the number replaced.
std::size_t replace_non_finite(HeightMap& map, std::string_view file, std::string_view format);

}  // namespace telenano::surface
