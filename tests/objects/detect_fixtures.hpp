// What the detection's tests share: generated scans of known spheres
// (objects/detect_bench.hpp) and the detected particle nearest to one.
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "telenano/objects/detect.hpp"
#include "telenano/objects/detect_bench.hpp"

namespace telenano::objects::testing {

inline constexpr double kPx = 4e-9;       // pixel of the generated scans [m]
inline constexpr double kTip = 20e-9;     // tip radius [m]
inline constexpr double kNoise = 0.1e-9;  // noise sigma [m]

// next-wave-notes B.2: the base width of a sphere's image, 4 sqrt(rR) for R >= r, 2 (r + R) otherwise.
inline double dilated_width(double r, double tip) { return tip >= r ? 4.0 * std::sqrt(r * tip) : 2.0 * (r + tip); }

// 256 x 256 px over 1.024 um, imaged with kTip.
inline ImagedScan scan_of(std::vector<TrueParticle> ps, surface::Plane substrate = {}, double noise = kNoise,
                          std::uint64_t seed = 7) {
  return image_spheres(256, 256, 256 * kPx, 256 * kPx, substrate, std::move(ps), kTip, noise, seed);
}

// The detected particle nearest to (x, y), or nullptr when none lies within 2 px.
inline const DetectedParticle* nearest(const Detection& d, double x, double y) {
  const DetectedParticle* best = nullptr;
  double best_d = 2 * kPx;
  for (const DetectedParticle& p : d.particles) {
    const double e = std::hypot(p.x - x, p.y - y);
    if (e < best_d) {
      best_d = e;
      best = &p;
    }
  }
  return best;
}

// Three spheres of 6, 10 and 15 nm, apart.
inline const std::vector<TrueParticle> kThree = {
    {300e-9, 700e-9, 6e-9}, {650e-9, 620e-9, 10e-9}, {480e-9, 250e-9, 15e-9}};

}  // namespace telenano::objects::testing
