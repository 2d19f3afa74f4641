// Scans of known particles, for the detection's tests and for what
// `telenano bench objects` times: spheres resting on a plane substrate,
// imaged by a spherical tip (grey-scale dilation, exact for spheres:
// next-wave-notes B.2), plus Gaussian noise of a fixed seed. Setup-time code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "telenano/surface/height_map.hpp"
#include "telenano/surface/processing.hpp"

namespace telenano::objects {

// A particle of the generated scan: centre (x, y) in frame S [m], radius [m].
struct TrueParticle {
  double x = 0.0, y = 0.0, radius = 0.0;
};

struct ImagedScan {
  surface::HeightMap map;               // z in metres
  std::vector<TrueParticle> particles;  // as placed
  surface::Plane substrate;             // z = a + bx x + by y in frame S [m]
  double tip_radius = 0.0;              // [m]
  double noise_sigma = 0.0;             // [m]
};

// The image of `particles` resting on the plane `substrate` over a map of
// xres x yres pixels covering xreal x yreal [m], scanned by a spherical tip
// of radius tip_radius (a sphere-capped cylinder: its shank is vertical), plus
// white Gaussian noise of noise_sigma [m] drawn from `seed`. Each pixel is
// the highest of the substrate and of each sphere's dilated image, the tip's
// apex when its sphere touches the particle's: c_z + sqrt((R + r)^2 - d^2) - R
// within d <= R + r (c_z the particle centre's height, d the lateral distance).
ImagedScan image_spheres(std::size_t xres, std::size_t yres, double xreal, double yreal,
                         const surface::Plane& substrate, std::vector<TrueParticle> particles, double tip_radius,
                         double noise_sigma, std::uint64_t seed);

// The benchmark's scan: pixels x pixels over pixels x 4 nm, about
// pixels^2 / 16000 particles (1049 at 4096) of radius 4..12 nm placed at
// random without touching, a 20 nm tip, 0.1 nm of noise, a slight tilt.
ImagedScan make_detect_bench_scan(std::size_t pixels = 4096, std::uint64_t seed = 1);

}  // namespace telenano::objects
