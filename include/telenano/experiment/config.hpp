// The configuration of an experiment: every parameter of the pipeline, read
// from a TOML file whose shipped default, configs/paper.toml, holds the
// paper's values (Sec. 5) with the section each comes from.
//
// Keys (all optional; SI units; a missing key keeps the paper's value):
//   [surface]    spec, channel, objects (a scene file), start ("highest" | "centre"), clearance
//   [tip]        radius, youngs_modulus, poisson, work_of_adhesion, z0
//   [sample]     youngs_modulus, poisson
//   [forces]     van_der_waals, hamaker, capillary, relative_humidity, friction_coefficient
//   [friction]   law ("lugre", "coulomb", "tomlinson"), bristle_stiffness, static_ratio,
//                stribeck_speed, viscous, lattice_constant, corrugation (slave/surface_friction.hpp)
//   [cantilever] length, width, thickness, tip_height, kz, tilt_deg, poisson,
//                youngs_modulus, yield_strength, density
//   [sensor]     sensitivity, lateral_sensitivity, electronic_noise, adc_bits, temperature
//   [stage]      sensor_noise (the three axes'), drift_x, drift_y, drift_z (the axes' drift_rate [m/s])
//   [master]     device, spec, profile, depth, approach_time, hold_time,
//                retract_time, width, period, cycles
//   [control]    architecture ("position-force" | "position-position"),
//                alpha_p, alpha_f, passivity, local_damping, force_filter ("kalman" | "off"),
//                force_filter_tracking_index, force_filter_gate,
//                force_filter_free_lateral_tracking_index
//   [loop]       rate_hz, max_substep, seed
//   [touch_xy]   height, offset, travel, period
//   [objects]    tip_material, substrate_material, gravity, rolling_distance_per_radius,
//                tip_friction, default_friction, kinetic_fraction, max_step, search_range,
//                rod_piece_capacity (objects::ObjectWorldParameters)
//   [push_particle] x, y, radius, material, apex_height, gap, push, speed, hold
//   [push_rod]   x, y, length, radius, material, end_arm, apex_height, gap, push, speed, hold
//   [drift]      duration, rescan_period, window, px, line_rate, max_shift_px, x, y, radius,
//                material, clearance, kalman, measurement_sigma_xy, measurement_sigma_z,
//                velocity_noise, trace_period
//   [render]     width, height
// An unknown key or table, a value of the wrong type or a syntax error is a
// FormatError naming the file, the key and (for syntax) the line. Values are
// then checked by the models themselves (InvalidParameter naming the field).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "telenano/runtime/teleop_stack.hpp"

namespace telenano::experiment {

// The x-y touch of Fig. 9: the tip, at `height` above the substrate beside
// the feature the surface's highest pixel belongs to, starts `offset` from the
// feature's axis along -x and moves `travel` (master) along +x into its flank and back.
struct TouchXyParams {
  double height = 350e-9;  // tip height above the lowest point of the scan [m]
  double offset = 260e-9;  // lateral start distance from the feature's axis [m]
  double travel = 104e-3;  // master travel along +x of D [m] (x alpha_p at the tip)
  double period = 4.0;     // one out-and-back [s]
};

// push-particle (docs/objects.md, "Experiments"): a sphere on the substrate,
// the tip brought to its -x side and the master moved to push it along +x.
struct PushParticleParams {
  double x = 1.0e-6, y = 1.0e-6;  // the sphere's centre [m] (the middle of the 2 um scan)
  double radius = 25e-9;          // [m]: a 50 nm gold colloid, as pushed by Sitti & Hashimoto (2000)
  std::string material = "gold";
  // The tip's apex above the substrate while it pushes [m]: well below the
  // sphere's centre (a push 20 deg below the horizontal), and high enough
  // that the tilted beam, which dips about 0.1 nm per nN pushed along x,
  // keeps the tip off the substrate (at 2 nm it lands there and the push
  // becomes a contact-mode sweep with the substrate's friction in it).
  double apex_height = 8e-9;
  double gap = 1e-9;      // tip-sphere gap at the start [m]
  double push = 300e-9;   // commanded tip travel along +x [m] (the 300 nm)
  double speed = 100e-9;  // [m/s]: 3 s for the push, a slow quasi-static push
  double hold = 0.3;      // still before and after the push [s]
};

// push-rod (docs/objects.md, "Experiments"): a nanotube along x pushed
// along +y twice, each time from rest: near one end (it turns about its
// friction pivot) and at its middle (it bends, then breaks).
struct PushRodParams {
  double x = 1.0e-6, y = 1.0e-6;  // the rod's centre [m]
  double length = 500e-9;         // [m] (the 500 nm tube)
  // Outer radius [m]: a 28 nm multiwalled tube (Falvo et al. 1997 bent tubes
  // of 20-30 nm), for which a middle push bends the 500 nm chain until it
  // breaks and an end push turns it whole (docs/objects.md gives the strains;
  // at 15 nm the middle push saturates at 6.22 %, under the 6.3 % it breaks at).
  double radius = 14e-9;
  std::string material = "cnt";
  double end_arm = 0.4;  // the end push's distance from the centre / length [-]
  // Tip apex above the substrate [m]: low on the tube's side, so that the
  // hundreds of nN the tube's adhesion asks for (docs/objects.md) press it
  // sideways more than they lift the tip over it.
  double apex_height = 1.5e-9;
  double gap = 1e-9;      // tip-rod gap at the start [m]
  double push = 300e-9;   // commanded tip travel along +y, each push [m]
  double speed = 100e-9;  // [m/s]
  double hold = 0.3;      // still before and after each push [s]
};

// drift (docs/imaging.md, "Drift: measured and compensated"): the tip held
// over a feature for `duration` while the stage drifts at its rates
// (stage.axes[i].drift_rate), the feature rescanned every `rescan_period`,
// each rescan registered against the first and the estimated drift fed
// forward to the stage (Mokaberi & Requicha, IEEE T-ASE 3:199, 2006).
struct DriftParams {
  double duration = 600.0;      // the session [s]: 10 minutes, 12 nm of drift at the default rates
  double rescan_period = 30.0;  // [s]: a rescan every 30 s, 20 over the session
  double window = 300e-9;       // side of the local rescan's square window [m]: the feature and its flat
  std::size_t px = 64;          // pixels on each side [-]: 4.7 nm pixels, a 21 s rescan at line_rate
  // Lines per second [Hz]: 1.8 um/s over the 300 nm window, under the 2.8
  // um/s at which the default contact loop parachutes off a tall feature
  // (docs/imaging.md, "Scanning"), and 21 s a rescan, inside the period.
  double line_rate = 3.0;
  std::size_t max_shift_px = 8;   // registration search [px]: 38 nm, three times the session's drift
  double x = 1.0e-6, y = 1.0e-6;  // the feature's centre [m] (the middle of the 2 um scan)
  double radius = 25e-9;          // the feature, a sphere [m]: a 50 nm gold colloid (as pushed in push-particle)
  std::string material = "gold";
  // Tip apex above the feature's top while held [m]: out of reach of the
  // surface forces (the van der Waals tail is far below the sensor's noise at 20 nm).
  double clearance = 20e-9;
  bool kalman = true;                    // false: the least-squares line through the rescans
  double measurement_sigma_xy = 0.1e-9;  // the registration's lateral precision [m] (drift_estimator.hpp)
  double measurement_sigma_z = 0.15e-9;  // and its z precision [m]
  double velocity_noise = 1e-28;         // the velocity's random walk [m^2/s^3] (drift_estimator.hpp)
  double trace_period = 1.0;             // a row of trace.csv every [s]
};

struct RenderParams {
  std::size_t width = 800;   // frames of deform-sequence [px]
  std::size_t height = 600;  // [px]
};

// [security] of a station's configuration: DDS Security (telenano/net/security.hpp).
struct SecurityConfig {
  std::string dir;      // a keystore made by `telenano keys` or an enclave ("": none)
  std::string enclave;  // the keystore's enclave ("": the command's role)
};

struct ExperimentConfig {
  runtime::StackConfig stack;  // surface, device, controller, instrument, loop
  SecurityConfig security;
  TouchXyParams touch_xy;
  PushParticleParams push_particle;
  PushRodParams push_rod;
  DriftParams drift;
  RenderParams render;
  std::string source = "built-in paper defaults";  // where it was read from
};

// The paper's values (identical to configs/paper.toml).
ExperimentConfig paper_config();

// The pushing experiments' defaults (identical to configs/push-particle.toml):
// the paper's tip, cantilever and loop over a flat silicon substrate.
ExperimentConfig push_config();
// push-rod's (identical to configs/push-rod.toml): push_config() with a
// 40 N/m lever, stiff enough to push a nanotube held by its adhesion.
ExperimentConfig push_rod_config();

// drift's (identical to configs/drift.toml): push_config(), its silicon wafer
// and the paper's instrument with the stage's default drift.
ExperimentConfig drift_config();

// Reads a TOML file over `base` (default: the paper defaults). Throws FileError / FormatError.
ExperimentConfig load_config(const std::filesystem::path& path);
ExperimentConfig load_config(const std::filesystem::path& path, const ExperimentConfig& base);

// The same from TOML text (`name` is used in messages).
ExperimentConfig parse_config(const std::string& text, const std::string& name);
ExperimentConfig parse_config(const std::string& text, const std::string& name, const ExperimentConfig& base);

}  // namespace telenano::experiment
