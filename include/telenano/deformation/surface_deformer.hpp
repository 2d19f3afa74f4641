// The deformed surface under the tip, updated on-line from the tip contact
// with the fuzzy rules of fuzzy_rules.hpp (paper Sec. 4.2.1), frame S, SI.
//
// The deformer keeps the undeformed scan (read-only after construction) and
// a deformed working copy of it. An update at a new contact touches only the
// patch where the Gaussians exceed exp(-cutoff^2) -- a rectangle of
// cutoff * q_side on each side of the contact, clipped to the map and capped
// at max_patch_half_width pixels from the contact pixel -- so its cost is
// bounded by the cap and does not grow with the scan:
//   elastic (default): the previously written patch is first copied back from
//     the scan, then scan + D is written over the new patch. When the tip
//     leaves (release()) the surface returns to the scan, bit for bit;
//   plastic (scratching, pushing): nothing is restored and the new dent is
//     combined with what is there by min(current, scan + D), so marks stay and
//     a repeated touch at one place does not dig deeper than its own d0.
// Each update reports the two rectangles it changed, so a viewer uploads only
// those. Beyond the cutoff D is set to 0: a step of at most
// exp(-cutoff^2) d0 (1.2e-4 d0 at the default 3) at the patch border; with the
// cap in effect the step is larger and the update says so (capped).
//
// Real-time contract: touch() and release() are noexcept, allocate nothing
// (all buffers sized in the constructor), take no lock and are O(cap^2).
// The constructor allocates and throws. One owner, one thread: not copyable.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "telenano/deformation/fuzzy_rules.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::deformation {

enum class Recovery {
  kElastic,  // the surface springs back when the tip moves on or leaves
  kPlastic,  // every dent stays (min with the existing surface)
};

// Read-only setup parameters.
struct DeformerParams {
  double spread_per_contact_radius = 0.0;  // k in q = k a [-]; 0: the calibrated kSpreadPerContactRadius
  double min_spread_pixels = 0.5;          // floor of q in pixels of the scan [-], > 0: below half a pixel
                                           // the grid cannot show the width anyway
  double cutoff_spreads = 3.0;             // patch half-size in spreads [-], in [1, 10]
  std::size_t max_patch_half_width = 64;   // cap of the patch half-size [px], in [1, 1024]: at most
                                           // (2 cap + 1)^2 pixels written per update (16641 by default)
  Recovery recovery = Recovery::kElastic;
};

// A rectangle of pixels, rows from the top (HeightMap storage order).
struct PixelRect {
  std::size_t row0 = 0;  // first row [px]
  std::size_t col0 = 0;  // first column [px]
  std::size_t rows = 0;  // [px], 0 for an empty rectangle
  std::size_t cols = 0;  // [px]

  bool empty() const noexcept { return rows == 0 || cols == 0; }
  std::size_t pixels() const noexcept { return rows * cols; }
};

// What one update changed (the viewer's "dirty rectangles").
struct DeformationUpdate {
  PixelRect restored;    // pixels copied back from the scan (elastic mode; empty in plastic mode)
  PixelRect written;     // pixels holding the new dent
  bool capped = false;   // the cutoff patch was larger than the cap and was cut
  bool ignored = false;  // non-finite input: nothing changed
};

class SurfaceDeformer {
 public:
  // Takes the scan (validated: HeightMap::validate, lateral unit "m"; z in
  // metres) and the parameters. Throws InvalidParameter naming "scan.*",
  // "spread_per_contact_radius", "min_spread_pixels", "cutoff_spreads" or
  // "max_patch_half_width". Allocates the working copy and the buffers.
  SurfaceDeformer(surface::HeightMap scan, const DeformerParams& params);
  SurfaceDeformer(const SurfaceDeformer&) = delete;
  SurfaceDeformer& operator=(const SurfaceDeformer&) = delete;

  // The undeformed scan and the deformed surface (valid until the next update).
  const surface::HeightMap& scan() const noexcept { return scan_; }
  const surface::HeightMap& deformed() const noexcept { return deformed_; }
  const DeformerParams& params() const noexcept { return params_; }
  // k actually used [-] (the calibrated value when params gave 0).
  double spread_per_contact_radius() const noexcept { return rule_params_.spread_per_contact_radius; }

  // The tip presses at `contact` (frame S). depth <= 0 is "touching without
  // indenting": no dent, like release() in elastic mode. Any non-finite field:
  // ignored (counted, nothing changes). A contact off the map deforms the part
  // of its patch that lies on the map. Real-time safe.
  DeformationUpdate touch(const TipContact& contact) noexcept;

  // The tip leaves: elastic mode restores the last patch from the scan,
  // plastic mode keeps it. Real-time safe.
  DeformationUpdate release() noexcept;

  // Back to the scan everywhere (also forgets plastic marks). O(pixels), no
  // allocation; not for the haptic tick.
  void reset() noexcept;

  // The rules of the last touch with a dent (valid when in_contact()).
  const RuleSet& rules() const noexcept { return rules_; }
  bool in_contact() const noexcept { return in_contact_; }

  // Warning counters (never reset by the loop).
  std::uint32_t ignored_inputs() const noexcept { return ignored_inputs_; }
  std::uint32_t capped_updates() const noexcept { return capped_updates_; }

 private:
  PixelRect restore_last() noexcept;
  PixelRect patch_of(const RuleSet& set, bool& capped) const noexcept;

  surface::HeightMap scan_;
  surface::HeightMap deformed_;
  DeformerParams params_;
  RuleParams rule_params_;
  std::vector<double> ax_;  // x memberships of the patch columns (preallocated, 2 cap + 1)
  std::vector<double> ay_;  // y memberships of the patch rows (preallocated, 2 cap + 1)
  std::vector<double> xs_;  // x of the patch columns in S [m] (preallocated, 2 cap + 1)
  RuleSet rules_;
  PixelRect last_;  // patch written by the last touch (elastic: to restore)
  bool in_contact_ = false;
  std::uint32_t ignored_inputs_ = 0;
  std::uint32_t capped_updates_ = 0;
};

}  // namespace telenano::deformation
