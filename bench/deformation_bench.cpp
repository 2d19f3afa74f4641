// Google Benchmark view of the deformation module: the patch update against
// its patch size (the cap bounds it) and against the scan size (it should
// not matter), the rule set construction, and the full-grid baseline.
#include <cmath>

#include <benchmark/benchmark.h>

#include "telenano/deformation/elastic_reference.hpp"
#include "telenano/deformation/surface_deformer.hpp"

namespace {

using namespace telenano;

surface::HeightMap scan_of(std::size_t n) {
  const double side = static_cast<double>(n) * 1e-9;  // 1 nm pixels
  surface::HeightMap m = surface::make_height_map(n, n, side, side);
  for (std::size_t i = 0; i < m.data.size(); ++i) m.data[i] = static_cast<surface::Sample>(1e-9 * std::sin(0.001 * static_cast<double>(i)));
  return m;
}

deformation::TipContact circling(std::size_t n, std::int64_t i, double a) {
  const double c = 0.5 * static_cast<double>(n) * 1e-9, t = 0.01 * static_cast<double>(i);
  return {c + 40e-9 * std::cos(t), c + 40e-9 * std::sin(t), 2e-9, a};
}

// Update cost vs scan size at a fixed 10 nm contact radius (95 x 95 px patch).
void BM_UpdateVsScan(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  deformation::SurfaceDeformer d(scan_of(n), {});
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(d.touch(circling(n, i++, 10e-9)).written.rows);
}
BENCHMARK(BM_UpdateVsScan)->Arg(200)->Arg(1024)->Arg(4096)->Unit(benchmark::kMicrosecond);

// Update cost vs contact radius on a 1024 px scan, up to the default cap.
void BM_UpdateVsContactRadius(benchmark::State& state) {
  const double a = static_cast<double>(state.range(0)) * 1e-9;
  deformation::SurfaceDeformer d(scan_of(1024), {});
  std::int64_t i = 0;
  std::size_t px = 0;
  for (auto _ : state) px = d.touch(circling(1024, i++, a)).written.pixels();
  state.counters["patch_px"] = static_cast<double>(px);
}
BENCHMARK(BM_UpdateVsContactRadius)->Arg(1)->Arg(3)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMicrosecond);

void BM_MakeRules(benchmark::State& state) {
  const surface::HeightMap scan = scan_of(256);
  const deformation::RuleParams rp{deformation::kSpreadPerContactRadius, 0.5e-9};
  std::int64_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(deformation::make_rules(scan, circling(256, i++, 5e-9), rp));
}
BENCHMARK(BM_MakeRules);

void BM_FullRecompute(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const surface::HeightMap scan = scan_of(n);
  surface::HeightMap out = scan;
  const deformation::RuleParams rp{deformation::kSpreadPerContactRadius, 0.5e-9};
  std::int64_t i = 0;
  for (auto _ : state) {
    deformation::apply_rules_full(scan, deformation::make_rules(scan, circling(n, i++, 10e-9), rp), out);
    benchmark::DoNotOptimize(out.data.data());
  }
}
BENCHMARK(BM_FullRecompute)->Arg(200)->Arg(1024)->Unit(benchmark::kMillisecond);

}  // namespace
