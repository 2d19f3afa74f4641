// Tick marks and units of the axes, the scale bar and the colour bar: round
// steps (1, 2 or 5 times a power of ten) and the SI prefix that keeps the
// labels short. Pure functions: noexcept; ticks() allocates its result.
#pragma once

#include <string_view>
#include <vector>

namespace telenano::viewer {

// The round step (1, 2 or 5 x 10^k) that cuts `span` into about `count`
// parts; 0 for a span that is not finite and > 0 [same unit as span].
double nice_step(double span, int count) noexcept;

// The multiples of `step` in [lo, hi] (at most 1000 of them).
std::vector<double> ticks(double lo, double hi, double step);

// The largest round length (1, 2 or 5 x 10^k) not above `limit` [m]; 0 when limit <= 0.
double nice_length_below(double limit) noexcept;

struct LengthUnit {
  double per_metre = 1.0;  // multiply metres by this to get the unit
  std::string_view name;   // "nm", "um" ... (the micro sign as "\u00b5m")
};

// The unit for lengths of this size [m]: pm below 1 nm, nm below 1 um, um
// below 1 mm, then mm.
LengthUnit length_unit(double size) noexcept;

}  // namespace telenano::viewer
