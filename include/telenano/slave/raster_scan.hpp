// The simulated AFM's imaging mode: it rasters its world with the stage it
// has (dynamics, hysteresis, creep, drift) and the z feedback loop of a real
// controller (docs/imaging.md, "Scanning").
//
// The world is its ideal image (imaging/world_image.hpp): the top surface
// dilated by the tip, the apex height at which the tip touches it. The fast
// axis x runs trace then retrace, one line per 1/line_rate; the slow axis y
// steps a row per line, top row first. Both follow the raster closed-loop on
// the stage's position sensors (an integral servo that takes out hysteresis
// and creep, as in closed-loop scanners), or open-loop, the raw piezo. A PI loop moves the z
// piezo to hold the deflection (contact) or the oscillation amplitude
// (tapping) at its setpoint; its finite bandwidth shows as feedback error on
// steep edges and as parachuting where the surface falls away faster than
// the loop follows. Each pixel averages the loop's samples within it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "telenano/slave/simulated_afm.hpp"
#include "telenano/surface/height_map.hpp"

namespace telenano::slave {

enum class ScanMode : std::uint8_t {
  kContact = 0,  // the loop holds the deflection: setpoint a force [N]
  kTapping = 1,  // the loop holds the amplitude: setpoint a fraction of the free amplitude [-]
};

struct ScanFeedback {
  // Closed-loop bandwidth f_c of the z loop [Hz], > 0; 0: the mode's default
  // (contact 300 Hz, a tenth of the z flexure's 3 kHz resonance, whose peak
  // the loop must not excite; tapping a quarter of the amplitude's own
  // bandwidth 1 / (2 pi tau_A)). The integral gain is Ki = 2 pi f_c (1 + Kp).
  double bandwidth = 0.0;
  double proportional_gain = 0.2;  // Kp [-], >= 0: a little, for the phase margin
  double sample_rate = 10e3;       // loop samples per second [Hz], >= 20 f_c; at least 2 per pixel are taken
};

struct LateralServo {
  bool closed_loop = true;  // false: the drive alone, hysteresis and creep in the image
  // Bandwidth of the x-y integral servo [Hz], > 0: a tenth of the 1.5 kHz
  // flexure, whose resonance the servo must leave alone; it holds the
  // hysteresis to about alpha v / (2 pi f) (1.3 nm at 4 um/s).
  double bandwidth = 100.0;
};

struct TappingParameters {
  double free_amplitude = 20e-9;  // A0 [m], > 0: a typical ambient tapping amplitude (Garcia & Perez 2002)
  double quality_factor = 400.0;  // Q [-], > 0: a silicon cantilever in air (Garcia & Perez 2002, Sec. 2)
  double resonance = 0.0;         // f0 [Hz]; 0: the cantilever's first flexural mode
};

struct ScanParameters {
  ScanMode mode = ScanMode::kContact;
  double setpoint = 0.0;   // contact: force [N] (0: 10 nN, 1.25 nm on the paper's 8 N/m lever);
                           // tapping: A_sp / A0 [-] in (0, 1) (0: 0.8, a light tap)
  double line_rate = 1.0;  // lines (trace + retrace) per second [Hz], > 0
  ScanFeedback feedback;
  LateralServo lateral;
  TappingParameters tapping;
  std::uint64_t seed = 1;  // noise of the sensors
};

// Channel ids of a scan, in file order.
enum ScanChannel : int {
  kHeightTrace = 0,  // the z drive, as a controller's topography [m]
  kHeightRetrace = 1,
  kErrorTrace = 2,  // measured minus setpoint: force [N] (contact) or amplitude [m] (tapping)
  kErrorRetrace = 3,
  kZSensorTrace = 4,  // the z piezo's position sensor [m]: no z hysteresis or creep, only its noise
  kZSensorRetrace = 5,
  kScanChannels = 6,
};

struct ScanResult {
  std::vector<surface::HeightMap> channels;  // kScanChannels maps, the world's size and frame
  double seconds_simulated = 0.0;            // the frame and the landing before it [s]
  std::size_t loop_steps = 0;
  double sample_rate = 0.0;  // the loop's sample rate as run [Hz]
  double bandwidth = 0.0;    // f_c as run [Hz]
  double setpoint = 0.0;     // as run: deflection [m] (contact) or amplitude [m] (tapping)
  // The error channels' value with the tip off the surface (-the setpoint
  // force [N], or A0 - A_sp [m]): where a line reads near it, the tip had
  // lost the surface (parachuting) and the height there is not the surface's.
  double free_error = 0.0;
  std::uint64_t travel_clamps = 0;  // loop steps in which the z stroke hit its travel
};

// Rasters `world` (xres x yres over its xreal x yreal, frame S of the window)
// with `instrument`'s cantilever, stage and sensor. Not real-time (it owns
// its stage; the slave's rescans run it between ticks). Throws
// InvalidParameter naming "--setpoint", "--line-rate", "feedback.bandwidth",
// "feedback.sample_rate", "lateral.bandwidth", "tapping.*" or the instrument's fields.
ScanResult raster_scan(const surface::HeightMap& world, const SimulatedAfmParameters& instrument,
                       const ScanParameters& p);

}  // namespace telenano::slave
