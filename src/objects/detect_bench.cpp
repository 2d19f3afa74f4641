// Generated scans of spheres imaged by a spherical tip (detect_bench.hpp).
#include "telenano/objects/detect_bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace telenano::objects {
namespace {

// splitmix64: a small generator whose stream is the same on every platform.
struct SplitMixBench {
  std::uint64_t state;
  std::uint64_t next() noexcept {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in (0, 1).
  double uniform() noexcept { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
};

}  // namespace

ImagedScan image_spheres(std::size_t xres, std::size_t yres, double xreal, double yreal,
                         const surface::Plane& substrate, std::vector<TrueParticle> particles, double tip_radius,
                         double noise_sigma, std::uint64_t seed) {
  ImagedScan out;
  out.map = surface::make_height_map(xres, yres, xreal, yreal);
  out.substrate = substrate;
  out.tip_radius = tip_radius;
  out.noise_sigma = noise_sigma;
  surface::HeightMap& m = out.map;
  const double slope = std::sqrt(1.0 + substrate.bx * substrate.bx + substrate.by * substrate.by);
  // A tilted plane dilated by the tip's sphere: the plane raised by R (1/cos - 1).
  const double lift = tip_radius * (slope - 1.0);
  for (std::size_t r = 0; r < yres; ++r) {
    const double y = m.y_of_row(r);
    for (std::size_t c = 0; c < xres; ++c)
      m.set(r, c, substrate.a + substrate.bx * m.x_of_col(c) + substrate.by * y + lift);
  }
  std::vector<float> image(m.data.begin(), m.data.end());
  const double dx = m.dx(), dy = m.dy(), R = tip_radius;
  for (const TrueParticle& p : particles) {
    const double cz = substrate.a + substrate.bx * p.x + substrate.by * p.y + p.radius * slope;
    const double reach = R + p.radius, reach2 = reach * reach;
    const auto lo = [](double v) { return static_cast<std::ptrdiff_t>(std::floor(v)); };
    const std::ptrdiff_t c0 = std::max<std::ptrdiff_t>(0, lo((p.x - reach) / dx - 0.5));
    const std::ptrdiff_t c1 = std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(xres) - 1, lo((p.x + reach) / dx));
    const double yres_d = static_cast<double>(yres);
    const std::ptrdiff_t r0 = std::max<std::ptrdiff_t>(0, lo(yres_d - 0.5 - (p.y + reach) / dy));
    const std::ptrdiff_t r1 =
        std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(yres) - 1, lo(yres_d + 0.5 - (p.y - reach) / dy));
    for (std::ptrdiff_t r = r0; r <= r1; ++r) {
      const double ey = m.y_of_row(static_cast<std::size_t>(r)) - p.y;
      for (std::ptrdiff_t c = c0; c <= c1; ++c) {
        const double ex = m.x_of_col(static_cast<std::size_t>(c)) - p.x;
        const double d2 = ex * ex + ey * ey;
        if (d2 > reach2) continue;
        float& z = image[static_cast<std::size_t>(r) * xres + static_cast<std::size_t>(c)];
        z = std::max(z, static_cast<float>(cz + std::sqrt(reach2 - d2) - R));
      }
    }
  }
  // Box-Muller pairs of the seed's stream.
  SplitMixBench rng{seed};
  for (std::size_t i = 0; i < image.size(); i += 2) {
    const double rad = std::sqrt(-2.0 * std::log(rng.uniform())), angle = 6.283185307179586 * rng.uniform();
    image[i] = static_cast<float>(image[i] + noise_sigma * rad * std::cos(angle));
    if (i + 1 < image.size()) image[i + 1] = static_cast<float>(image[i + 1] + noise_sigma * rad * std::sin(angle));
  }
  std::copy(image.begin(), image.end(), m.data.begin());
  out.particles = std::move(particles);
  return out;
}

ImagedScan make_detect_bench_scan(std::size_t pixels, std::uint64_t seed) {
  const double pixel = 4e-9, side = static_cast<double>(pixels) * pixel, tip = 20e-9;
  const auto wanted = static_cast<std::size_t>(std::llround(static_cast<double>(pixels * pixels) / 16000.0));
  SplitMixBench rng{seed ^ 0x5DEECE66Dull};
  std::vector<TrueParticle> placed;
  // Each image's foot is 4 sqrt(rR) wide (B.2); neighbours keep 8 nm apart.
  const auto foot = [&](double r) { return 2.0 * std::sqrt(r * tip); };
  for (std::size_t attempt = 0; placed.size() < wanted && attempt < 50 * wanted; ++attempt) {
    TrueParticle p;
    p.radius = 4e-9 + 8e-9 * rng.uniform();
    const double edge = foot(p.radius) + 2 * pixel;
    p.x = edge + (side - 2 * edge) * rng.uniform();
    p.y = edge + (side - 2 * edge) * rng.uniform();
    bool clear = true;
    for (const TrueParticle& q : placed) {
      const double gap = foot(p.radius) + foot(q.radius) + 8e-9;
      if (std::abs(q.x - p.x) < gap && std::hypot(q.x - p.x, q.y - p.y) < gap) {
        clear = false;
        break;
      }
    }
    if (clear) placed.push_back(p);
  }
  const surface::Plane tilt{0.0, 1e-3, -5e-4};
  return image_spheres(pixels, pixels, side, side, tilt, std::move(placed), tip, 0.1e-9, seed);
}

}  // namespace telenano::objects
