#include "telenano/surface/synthetic.hpp"

#include <cmath>
#include <random>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "telenano/core/constants.hpp"
#include "telenano/core/error.hpp"
#include "telenano/core/validate.hpp"
#include "text_header.hpp"

namespace telenano::surface {
namespace {

HeightMap blank(std::size_t xres, std::size_t yres, double xreal, double yreal, std::string_view title) {
  require_positive("xreal", xreal);
  require_positive("yreal", yreal);
  HeightMap m = make_height_map(xres, yres, xreal, yreal);
  m.title = std::string(title);
  m.metadata.emplace_back("telenano:generator", std::string(title));
  return m;
}

// Uniform in [0, 1) from the 53 high bits, identical on every platform.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double gaussian(std::mt19937_64& rng) {
  // Box-Muller; 1 - u keeps the logarithm finite.
  const double u = 1.0 - uniform(rng), v = uniform(rng);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * kPi * v);
}

}  // namespace

HeightMap make_tips(const TipsParams& p) {
  HeightMap m = blank(p.xres, p.yres, p.xreal, p.yreal, "synthetic tips");
  require_positive("height", p.height);
  require_positive("pitch", p.pitch);
  require_open_interval("half_angle", p.half_angle, 0.0, kPi / 2);
  require_non_negative("apex_radius", p.apex_radius);
  // Sphere of radius Ra tangent to the cone: tangent at r_t = Ra cos(a),
  // where the cone of slope -cot(a) takes over.
  const double ra = p.apex_radius, ca = std::cos(p.half_angle), sa = std::sin(p.half_angle);
  const double rt = ra * ca, zt = p.height - ra + ra * sa, cot = ca / sa;
  for (std::size_t r = 0; r < m.yres; ++r) {
    const double y = m.y_of_row(r);
    const double v = y - p.pitch * (std::floor(y / p.pitch) + 0.5);
    for (std::size_t c = 0; c < m.xres; ++c) {
      const double x = m.x_of_col(c);
      const double u = x - p.pitch * (std::floor(x / p.pitch) + 0.5);
      const double rho = std::hypot(u, v);
      const double z = rho <= rt ? p.height - ra + std::sqrt(ra * ra - rho * rho) : zt - (rho - rt) * cot;
      m.set(r, c, std::max(z, 0.0));
    }
  }
  return m;
}

HeightMap make_particles(const ParticlesParams& p) {
  HeightMap m = blank(p.xres, p.yres, p.xreal, p.yreal, "synthetic particles");
  require_positive("radius", p.radius);
  if (p.count > 100000) throw InvalidParameter("count", static_cast<double>(p.count), "must be <= 100000");
  std::mt19937_64 rng(p.seed);
  std::vector<std::pair<double, double>> centres;
  const double R = p.radius;
  for (std::size_t k = 0; k < p.count; ++k) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double cx = uniform(rng) * p.xreal, cy = uniform(rng) * p.yreal;
      bool free = true;
      for (const auto& [ox, oy] : centres) free = free && std::hypot(cx - ox, cy - oy) >= 2 * R;
      if (free) {
        centres.emplace_back(cx, cy);
        break;
      }
    }
  }
  for (const auto& [cx, cy] : centres) {
    // Only the pixels under the particle's disc.
    const double dx = m.dx();
    const auto c0 = static_cast<std::size_t>(std::max(0.0, std::floor((cx - R) / dx)));
    const auto c1 = std::min(m.xres, static_cast<std::size_t>(std::max(0.0, std::ceil((cx + R) / dx))) + 1);
    for (std::size_t r = 0; r < m.yres; ++r) {
      const double y = m.y_of_row(r);
      if (std::abs(y - cy) > R) continue;
      for (std::size_t c = c0; c < c1; ++c) {
        const double d2 = (m.x_of_col(c) - cx) * (m.x_of_col(c) - cx) + (y - cy) * (y - cy);
        if (d2 < R * R) m.set(r, c, std::max(double{m.at(r, c)}, R + std::sqrt(R * R - d2)));
      }
    }
  }
  m.metadata.emplace_back("telenano:particles", std::to_string(centres.size()));
  return m;
}

HeightMap make_steps(const StepsParams& p) {
  HeightMap m = blank(p.xres, p.yres, p.xreal, p.yreal, "synthetic steps");
  require_positive("step_height", p.step_height);
  require_positive("terrace_width", p.terrace_width);
  require_finite("angle", p.angle);
  require_positive("edge_width", p.edge_width);
  const double ux = std::cos(p.angle), uy = std::sin(p.angle);
  const double k = p.terrace_width / p.edge_width, norm = std::tanh(0.5 * k);
  for (std::size_t r = 0; r < m.yres; ++r) {
    for (std::size_t c = 0; c < m.xres; ++c) {
      const double n = (m.x_of_col(c) * ux + m.y_of_row(r) * uy) / p.terrace_width;
      const double e = std::round(n), d = n - e;
      // Continuous across cells: at d = +-1/2 it meets the next terrace.
      m.set(r, c, p.step_height * (e - 0.5 + 0.5 * (1.0 + std::tanh(d * k) / norm)));
    }
  }
  return m;
}

HeightMap make_rough(const RoughParams& p) {
  HeightMap m = blank(p.xres, p.yres, p.xreal, p.yreal, "synthetic rough");
  require_positive("rms", p.rms);
  require_positive("correlation_length", p.correlation_length);
  std::mt19937_64 rng(p.seed);
  // Filtered in double; the samples are rounded to float once, at the end.
  std::vector<double> z(m.data.size());
  for (double& v : z) v = gaussian(rng);
  // Separable periodic Gaussian filter; kernel exp(-2 r^2 / L^2), whose
  // self-convolution gives the exp(-r^2 / L^2) autocorrelation.
  auto kernel = [&](double step, std::size_t n) {
    const double sigma = std::max(p.correlation_length / 2.0 / step, 1e-3);
    const auto half = std::min(static_cast<std::size_t>(std::ceil(3.0 * sigma)), n / 2);
    std::vector<double> k(2 * half + 1);
    for (std::size_t i = 0; i < k.size(); ++i) {
      const double t = static_cast<double>(i) - static_cast<double>(half);
      k[i] = std::exp(-0.5 * t * t / (sigma * sigma));
    }
    return k;
  };
  const auto kx = kernel(m.dx(), m.xres), ky = kernel(m.dy(), m.yres);
  const auto hx = static_cast<std::ptrdiff_t>(kx.size() / 2), hy = static_cast<std::ptrdiff_t>(ky.size() / 2);
  const auto nx = static_cast<std::ptrdiff_t>(m.xres), ny = static_cast<std::ptrdiff_t>(m.yres);
  std::vector<double> tmp(z.size());
  for (std::ptrdiff_t r = 0; r < ny; ++r) {
    for (std::ptrdiff_t c = 0; c < nx; ++c) {
      double s = 0.0;
      for (std::ptrdiff_t i = -hx; i <= hx; ++i)
        s += kx[static_cast<std::size_t>(i + hx)] * z[static_cast<std::size_t>(r * nx + ((c + i) % nx + nx) % nx)];
      tmp[static_cast<std::size_t>(r * nx + c)] = s;
    }
  }
  for (std::ptrdiff_t r = 0; r < ny; ++r) {
    for (std::ptrdiff_t c = 0; c < nx; ++c) {
      double s = 0.0;
      for (std::ptrdiff_t j = -hy; j <= hy; ++j)
        s += ky[static_cast<std::size_t>(j + hy)] * tmp[static_cast<std::size_t>(((r + j) % ny + ny) % ny * nx + c)];
      z[static_cast<std::size_t>(r * nx + c)] = s;
    }
  }
  double mean = 0.0;
  for (double v : z) mean += v;
  mean /= static_cast<double>(z.size());
  double var = 0.0;
  for (double v : z) var += (v - mean) * (v - mean);
  const double scale = var > 0.0 ? p.rms / std::sqrt(var / static_cast<double>(z.size())) : 0.0;
  for (std::size_t i = 0; i < z.size(); ++i) m.data[i] = static_cast<Sample>((z[i] - mean) * scale);
  return m;
}

HeightMap make_synthetic(std::string_view name, const std::map<std::string, std::string>& params) {
  // Each generator names its fields once; unknown keys are errors so that a
  // typo never silently falls back to a default.
  struct Field {
    std::string_view key;
    double* real = nullptr;
    std::size_t* size = nullptr;
    std::uint64_t* seed = nullptr;
  };
  // Every generator has the grid's four fields, then its own.
  auto apply = [&](auto& p, std::initializer_list<Field> own) {
    const Field grid[] = {
        {"xres", nullptr, &p.xres}, {"yres", nullptr, &p.yres}, {"xreal", &p.xreal}, {"yreal", &p.yreal}};
    const std::span<const Field> lists[] = {grid, std::span<const Field>(own.begin(), own.size())};
    for (const auto& [key, text] : params) {
      const Field* f = nullptr;
      for (const auto& fields : lists)
        for (const auto& cand : fields)
          if (cand.key == key) f = &cand;
      if (f == nullptr) {
        std::string keys;
        for (const auto& fields : lists)
          for (const auto& cand : fields) keys += fmt::format("{}{}", keys.empty() ? "" : ", ", cand.key);
        throw InvalidParameter(key, text, fmt::format("unknown parameter of synthetic:{} (known: {})", name, keys));
      }
      const auto v = detail::parse_double(text);
      if (!v || !std::isfinite(*v)) throw InvalidParameter(key, text, "not a finite number");
      if (f->real != nullptr) *f->real = *v;
      if (f->size != nullptr || f->seed != nullptr) {
        if (*v < 0 || *v != std::floor(*v) || *v > 9.0e15)
          throw InvalidParameter(key, *v, "must be a non-negative integer");
        if (f->size != nullptr) *f->size = static_cast<std::size_t>(*v);
        if (f->seed != nullptr) *f->seed = static_cast<std::uint64_t>(*v);
      }
    }
  };
  if (name == "tips") {
    TipsParams p;
    apply(p,
          {{"height", &p.height}, {"pitch", &p.pitch}, {"half_angle", &p.half_angle}, {"apex_radius", &p.apex_radius}});
    return make_tips(p);
  }
  if (name == "particles") {
    ParticlesParams p;
    apply(p, {{"radius", &p.radius}, {"count", nullptr, &p.count}, {"seed", nullptr, nullptr, &p.seed}});
    return make_particles(p);
  }
  if (name == "steps") {
    StepsParams p;
    apply(p, {{"step_height", &p.step_height},
              {"terrace_width", &p.terrace_width},
              {"angle", &p.angle},
              {"edge_width", &p.edge_width}});
    return make_steps(p);
  }
  if (name == "rough") {
    RoughParams p;
    apply(p, {{"rms", &p.rms}, {"correlation_length", &p.correlation_length}, {"seed", nullptr, nullptr, &p.seed}});
    return make_rough(p);
  }
  throw InvalidParameter("synthetic surface", name, "unknown generator (known: tips, particles, steps, rough)");
}

}  // namespace telenano::surface
