// Particle detection in a scan (`telenano objects detect`): the scan is
// levelled, the particles are found as grains (a threshold, then a watershed
// that separates touching neighbours), each one's apex is fitted to
// sub-pixel precision and its radius is half its height above the local
// substrate. docs/objects.md, "Detecting particles in a scan", has the
// algorithm and why the radius is taken from the height (tip dilation).
// Setup-time code: allocates, throws; not real-time safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "telenano/objects/scene.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::objects {

// How the scan is levelled before the grains are searched.
enum class DetectLevelling {
  kPlane,  // least-squares plane, fitted again without the particles (default)
  kLines,  // row medians, taken again without the particles
  kNone,   // as stored
};

// "plane", "lines", "none"; throws InvalidParameter("--level") otherwise.
DetectLevelling detect_levelling_by_name(std::string_view name);
std::string_view detect_levelling_name(DetectLevelling how) noexcept;

// The substrate's level and noise of a levelled scan: the median and the
// robust sigma 1.4826 MAD [m], over a regular subsample of at most about
// 2^20 samples (every k-th row and column).
struct RobustLevel {
  double median = 0.0;  // [m]
  double sigma = 0.0;   // [m]
};
RobustLevel robust_level(const surface::HeightMap& map);

// Levels `map` in place: the plane or the row medians, then again from the
// samples no higher than median + kMaskSigmas sigma (the particles left out,
// so that they neither tilt the plane nor lift their rows): the rows once,
// the plane on a subsample of about 2^18 samples until it no longer moves.
void level_for_detection(surface::HeightMap& map, DetectLevelling how);

// The automatic --min-height: kAutoMinHeightSigmas robust sigmas of the
// levelled scan (at least 1 % of its height range above the median, for a
// scan without noise).
inline constexpr double kAutoMinHeightSigmas = 6.0;
// Grains are the connected pixels above median + min(kMaskSigmas sigma,
// min_height / 2), at least median + min_height / 100.
inline constexpr double kMaskSigmas = 3.0;
// Touching grains stay apart when the dip between their apexes (on the
// 3 x 3 binomial mean) is deeper than kSplitSigmas sigma: the watershed's
// dynamic.
inline constexpr double kSplitSigmas = 2.0;
// A grain smaller than this is noise [px].
inline constexpr std::size_t kMinGrainPixels = 4;

struct DetectOptions {
  DetectLevelling levelling = DetectLevelling::kPlane;
  double min_height = 0.0;        // grains lower than this are ignored [m]; 0: automatic
  double min_height_floor = 0.0;  // the automatic min height is at least this [m], >= 0
};

// One particle, frame S [m].
struct DetectedParticle {
  double x = 0.0, y = 0.0;  // apex (sub-pixel) [m]
  double apex_z = 0.0;      // fitted apex height [m]
  double base_z = 0.0;      // local substrate: median of a ring just outside the grain [m]
  double height = 0.0;      // apex_z - base_z [m]
  double radius = 0.0;      // height / 2 [m]
  double width = 0.0;       // apparent (tip-dilated) base width [m]
  std::size_t pixels = 0;   // grain area [px]
};

struct Detection {
  surface::HeightMap levelled;              // the scan as levelled for the detection
  std::vector<DetectedParticle> particles;  // top row first, then left to right (by apex pixel)
  double median = 0.0;                      // substrate level of the levelled scan [m]
  double noise_sigma = 0.0;                 // robust sigma [m]
  double min_height = 0.0;                  // as used (given or automatic) [m]
  double mask_level = 0.0;                  // the grains' threshold [m]
  std::size_t grains = 0;                   // grains found before the min-height cut
  std::vector<std::uint32_t> fill_pixels;   // pixels covered by the particles (each grain dilated), sorted
  std::vector<float> fill_start;            // their starting value: the grain's base_z [m]
};

// Detects the particles in `map` (a height channel, z in metres). Throws
// InvalidParameter naming `where` for a z unit other than m, and
// InvalidParameter("--min-height") for a min_height that is negative or not
// finite (0 means automatic).
Detection detect_particles(surface::HeightMap map, const DetectOptions& options, std::string_view where);

// The levelled scan with the particles removed: every fill pixel solved
// from the substrate around it (harmonic fill: Laplace's equation with the
// surrounding samples as boundary, started from the grain's base_z).
surface::HeightMap fill_substrate(const Detection& detection);

// What detected_scene changed to make the scene valid.
struct DetectedScene {
  Scene scene;                     // the spheres, resting on the substrate
  std::vector<std::string> notes;  // one line per sphere shrunk or dropped
};

// The detected particles as spheres of `material`, validated and rested on
// `substrate` (fill_substrate's map). A sphere that overlaps a neighbour by
// more than kOverlapTolerance once resting is shrunk (the smaller of the two)
// until it just touches it; one that would shrink below a tenth of its
// radius is dropped. Throws InvalidParameter for an unknown material.
DetectedScene detected_scene(const Detection& detection, const surface::HeightMap& substrate,
                             const std::string& material);

}  // namespace telenano::objects
