// Synthetic surfaces, seeded and reproducible on every platform (own
// Gaussian sampler over std::mt19937_64, whose output the standard fixes).
// Heights in metres, lateral sizes in metres, z = 0 the substrate. Setup
// time: allocate, throw InvalidParameter naming the parameter.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "telenano/surface/height_map.hpp"

namespace telenano::surface {

// The array of silicon tips of the paper's Fig. 5 (a TGT1-like grating):
// cones with a spherical apex on a square lattice.
struct TipsParams {
  std::size_t xres = 256, yres = 256;   // [px]
  double xreal = 10e-6, yreal = 10e-6;  // [m]
  double height = 700e-9;               // apex above the substrate [m]
  double pitch = 3e-6;                  // lattice period [m]
  double half_angle = 0.4363;           // cone half-angle, 25 deg [rad]
  double apex_radius = 10e-9;           // apex curvature radius [m]
};
HeightMap make_tips(const TipsParams& p);

// Spherical nanoparticles resting on a flat substrate, random non-overlapping
// positions (rejection sampling; fewer than `count` when the area is full).
struct ParticlesParams {
  std::size_t xres = 256, yres = 256;  // [px]
  double xreal = 1e-6, yreal = 1e-6;   // [m]
  double radius = 20e-9;               // particle radius [m]
  std::size_t count = 30;              // particles wanted [-]
  std::uint64_t seed = 1;
};
HeightMap make_particles(const ParticlesParams& p);

// Atomic steps: terraces of `step_height`, `terrace_width` apart, rising
// along direction `angle` from +x, with tanh-smoothed edges.
struct StepsParams {
  std::size_t xres = 256, yres = 256;  // [px]
  double xreal = 1e-6, yreal = 1e-6;   // [m]
  double step_height = 0.314e-9;       // Si(111) bilayer step [m]
  double terrace_width = 100e-9;       // [m]
  double angle = 0.0;                  // rise direction [rad]
  double edge_width = 5e-9;            // edge smoothing length [m]
};
HeightMap make_steps(const StepsParams& p);

// Gaussian random rough surface: white noise filtered by a Gaussian kernel
// (periodic), autocorrelation ~ exp(-r^2 / correlation_length^2), scaled to
// exactly `rms` and zero mean.
struct RoughParams {
  std::size_t xres = 256, yres = 256;  // [px]
  double xreal = 1e-6, yreal = 1e-6;   // [m]
  double rms = 1e-9;                   // rms height [m]
  double correlation_length = 20e-9;   // [m]
  std::uint64_t seed = 1;
};
HeightMap make_rough(const RoughParams& p);

// A generator by name ("tips", "particles", "steps", "rough") with
// "key" -> value overrides of the fields above (same names, SI units; xres,
// yres, count, seed as numbers). Throws InvalidParameter for an unknown name
// or key, or a value out of range.
HeightMap make_synthetic(std::string_view name, const std::map<std::string, std::string>& params = {});

}  // namespace telenano::surface
