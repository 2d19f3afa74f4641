// The deform-sequence experiment (the paper's Fig. 10): four rendered frames
// of one approach into a soft sample through the whole pipeline,
//   1. far:     the tip 8 nm above the surface, no force;
//   2. close:   the most attractive force before contact (van der Waals): the cone points down;
//   3. contact: the first tick in contact with a clearly repulsive force (cone up,
//               red ball, the surface dented under the tip by the fuzzy model);
//   4. harder:  the largest repulsive force (larger cone, deeper dent),
// as PNGs plus a 2 x 2 contact sheet. The sample is soft so that the dent
// shows (polystyrene, E = 3 GPa: a few nm at 100 nN, where silicon gives
// 0.3 nm); the surface is a 300 nm rough patch. The run is made twice with the
// same seed: the first pass picks the ticks, the second renders them (the
// session is deterministic). The viewer replays the Session's deformation
// events on its own elastic SurfaceDeformer, as the GUI does. The cones show
// the model's force along the surface normal (the simulation's truth, as the
// paper's display drew its force calculation; friction, which chatters with
// the stage's closed-loop jitter, left aside); the sensed force, with the
// bridge noise, is in `sensed` and in the traces of touch-z.
#pragma once

#include <array>
#include <filesystem>
#include <string>

#include "telenano/experiment/config.hpp"
#include "telenano/experiment/touch.hpp"
#include "telenano/viewer/image.hpp"

namespace telenano::experiment {

struct DeformSequenceParams {
  std::string surface = "synthetic:rough,xreal=300e-9,yreal=300e-9,xres=200,yres=200,rms=1e-9,correlation_length=40e-9";
  double sample_youngs_modulus = 3e9;  // polystyrene [Pa]
  double sample_poisson = 0.34;        // [-]
  double depth = 50e-3;                // master travel down [m]: 50 nm at alpha_p = 1e-6
  double contact_force = 10e-9;        // frame 3: the first contact force above this [N]
};

struct SequenceFrame {
  std::string name;  // far, close, contact, harder
  std::size_t tick = 0;
  Vec3 tip_S = Vec3::Zero();          // tip apex (truth) [m]
  Vec3 f_T_S = Vec3::Zero();          // model force along the surface normal, drawn as the cone [N]
  Vec3 sensed = Vec3::Zero();         // the force estimated from the bridge [N]
  double gap = 0.0;                   // tip-sample separation along the normal [m]
  double ball_x = 0.0, ball_y = 0.0;  // where the ball is drawn in the frame [px from the top-left]
  bool cone_points_down = false;      // the cone's apex lies below its base
  bool in_contact = false;
  double dent = 0.0;          // deepest point of the displayed dent [m] (0: none)
  std::filesystem::path png;  // the rendered frame (empty when not rendered)
  viewer::RgbaImage image;    // its pixels
};

struct DeformSequenceResult {
  std::array<SequenceFrame, 4> frames;
  std::filesystem::path contact_sheet;
};

// Renders into `out` (created) when `render` is true; throws Error when no
// headless GL context exists (the message says which EGL step failed).
DeformSequenceResult run_deform_sequence(const ExperimentConfig& config, const DeformSequenceParams& params,
                                         const std::filesystem::path& out, bool render = true,
                                         const Progress& progress = {});

}  // namespace telenano::experiment
