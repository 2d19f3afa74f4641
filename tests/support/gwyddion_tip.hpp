// Gwyddion's own blind tip estimation (libgwyprocess's gwy_tip_estimate_full,
// Villarrubia's algorithm on heights quantised to 1/10000 of the image's
// range), for the tests that compare ours with it. Built only where
// Gwyddion's library headers are installed (libgwyddion20-dev, with
// libglib2.0-dev): TELENANO_HAVE_GWYDDION_TIP is then 1.
#pragma once

#include <cstddef>

#include "telenano/surface/height_map.hpp"

namespace telenano::test {

struct GwyddionTip {
  surface::HeightMap tip;  // as a tip map of ours (tip_shape.hpp): <= 0, 0 at the centre pixel [m]
  int refinements = 0;     // the places that refined it, as Gwyddion counts them
};

// Starts from the largest tip (0 everywhere, tip_px x tip_px on the image's
// pixels) and refines it over `image` with `threshold` [m], not using the
// image's edges.
GwyddionTip gwyddion_estimate_tip(const surface::HeightMap& image, std::size_t tip_px, double threshold);

}  // namespace telenano::test
