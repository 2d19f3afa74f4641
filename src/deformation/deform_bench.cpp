#include "telenano/deformation/deform_bench.hpp"

#include <cmath>
#include <cstddef>

#include "telenano/core/bench_timing.hpp"
#include "telenano/deformation/elastic_reference.hpp"
#include "telenano/deformation/fuzzy_rules.hpp"
#include "telenano/deformation/surface_deformer.hpp"

namespace telenano::deformation {
namespace {

constexpr double kPitch = 1e-9;           // [m]
constexpr double kContactRadius = 10e-9;  // a [m]: Si tip on polystyrene near 100 nN
constexpr double kDepth = 3e-9;           // d0 [m]

surface::HeightMap bench_scan(std::size_t n) {
  const double side = static_cast<double>(n) * kPitch;
  surface::HeightMap m = surface::make_height_map(n, n, side, side);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c)
      m.set(r, c, 1e-9 * std::sin(0.05 * static_cast<double>(c)) * std::cos(0.03 * static_cast<double>(r)));
  return m;
}

TipContact contact_at(std::size_t n, std::size_t i) {
  const double centre = 0.5 * static_cast<double>(n) * kPitch;
  const double t = 0.01 * static_cast<double>(i);
  return {centre + 40e-9 * std::cos(t), centre + 40e-9 * std::sin(t), kDepth, kContactRadius};
}

double update_us(std::size_t n) {
  SurfaceDeformer d(bench_scan(n), {});
  return 1e-3 * median_ns_per_call(
                    [&](std::size_t i) {
                      const DeformationUpdate u = d.touch(contact_at(n, i));
                      do_not_optimize(u.written.rows);
                    },
                    2000);
}

double full_recompute_us(std::size_t n) {
  const surface::HeightMap scan = bench_scan(n);
  surface::HeightMap out = scan;
  const RuleParams rp{kSpreadPerContactRadius, 0.5 * kPitch};
  return 1e-3 * median_ns_per_call(
                    [&](std::size_t i) {
                      const RuleSet rules = make_rules(scan, contact_at(n, i), rp);
                      apply_rules_full(scan, rules, out);
                      do_not_optimize(out.data[i % out.data.size()]);
                    },
                    1, 9);
}

}  // namespace

DeformBenchFigures bench_deformation() {
  DeformBenchFigures f;
  f.update_us_200 = update_us(200);
  f.update_us_1024 = update_us(1024);
  f.update_us_4096 = update_us(4096);
  f.full_recompute_us_1024 = full_recompute_us(1024);
  return f;
}

}  // namespace telenano::deformation
