// The configuration of an experiment: every parameter of the pipeline, read
// from a TOML file whose shipped default, configs/paper.toml, holds the
// paper's values (Sec. 5) with the section each comes from.
//
// Keys (all optional; SI units; a missing key keeps the paper's value):
//   [surface]    spec, channel, objects (a scene file), start ("highest" | "centre"), clearance
//   [tip]        radius, youngs_modulus, poisson, work_of_adhesion, z0
//   [sample]     youngs_modulus, poisson
//   [forces]     van_der_waals, hamaker, capillary, relative_humidity, friction_coefficient
//   [cantilever] length, width, thickness, tip_height, kz, tilt_deg, poisson,
//                youngs_modulus, yield_strength, density
//   [sensor]     sensitivity, electronic_noise, adc_bits, temperature
//   [master]     device, spec, profile, depth, approach_time, hold_time,
//                retract_time, width, period, cycles
//   [control]    architecture ("position-force" | "position-position"),
//                alpha_p, alpha_f, passivity, local_damping
//   [loop]       rate_hz, max_substep, seed
//   [touch_xy]   height, offset, travel, period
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

struct RenderParams {
  std::size_t width = 800;   // frames of deform-sequence [px]
  std::size_t height = 600;  // [px]
};

struct ExperimentConfig {
  runtime::StackConfig stack;  // surface, device, controller, instrument, loop
  TouchXyParams touch_xy;
  RenderParams render;
  std::string source = "built-in paper defaults";  // where it was read from
};

// The paper's values (identical to configs/paper.toml).
ExperimentConfig paper_config();

// Reads a TOML file over the paper defaults. Throws FileError / FormatError.
ExperimentConfig load_config(const std::filesystem::path& path);

// The same from TOML text (`name` is used in messages).
ExperimentConfig parse_config(const std::string& text, const std::string& name);

}  // namespace telenano::experiment
