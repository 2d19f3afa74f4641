// Google Benchmark view of the slave: the piezo stage substep, the
// tip-surface equilibrium alone (in contact) and the whole simulated-AFM
// substep on 1024^2 and 4096^2 maps, with the quasi-static cantilever and
// with its first flexural mode.
#include <benchmark/benchmark.h>

#include "bench_scene.hpp"
#include "telenano/slave/simulated_afm.hpp"
#include "telenano/surface/sampling.hpp"

namespace {

using namespace telenano;

void BM_PiezoStageStep(benchmark::State& st) {
  const slave::PiezoStage stage(slave::default_stage());
  slave::PiezoStageState s = stage.make_state();
  slave::Rng rng(1);
  double u = 0.0;
  for (auto _ : st) {
    u += 1e-6;
    benchmark::DoNotOptimize(stage.step(s, Vec3(u, -u, 0.5 * u), 1e-5, rng));
  }
}
BENCHMARK(BM_PiezoStageStep);

void BM_TipInteractionContact(benchmark::State& st) {
  const surface::HeightMap map = slave::bench_steps_map(1024);
  const physics::Cantilever c(slave::paper_cantilever());
  const slave::TipInteraction ti(slave::TipInteractionParameters{}, c);
  slave::TipInteractionState s;
  const double z0 = surface::sample_bicubic(map, 0.2e-6, 1e-6).z;
  for (double z = z0 + 1e-9; z > z0 - 2e-9; z -= 1e-11) ti.step(map, Vec3(0.2e-6, 1e-6, z), Vec3::Zero(), s);
  double x = 0.2e-6, dx = 2e-10;
  for (auto _ : st) {
    x += dx;
    if (x > 1.2e-6 || x < 0.2e-6) dx = -dx;
    ti.step(map, Vec3(x, 1e-6, z0 - 2e-9), Vec3(20e-6, 0, 0), s);
    benchmark::DoNotOptimize(s.output.normal_force);
  }
}
BENCHMARK(BM_TipInteractionContact);

// One substep sliding in contact at 20 um/s (the scene of `telenano bench
// slave`), with the quasi-static cantilever (10 us substeps) or with its
// first flexural mode at the substep that resolves it (T0/20, 0.29 us).
void slide_in_contact(benchmark::State& st, bool flexural_mode) {
  const surface::HeightMap map = slave::bench_steps_map(static_cast<std::size_t>(st.range(0)));
  slave::SimulatedAfmParameters p;
  p.substeps = 1;
  p.cantilever_mode.enabled = flexural_mode;
  const double z0 = surface::sample_bicubic(map, 0.2e-6, 1e-6).z;
  p.stage.coarse.position = Vec3(0.2e-6, 1e-6, z0 + 1e-9);
  slave::SimulatedAfm afm(p, map);
  const slave::CantileverMode mode(p.cantilever_mode, afm.cantilever());
  const double h = flexural_mode ? mode.period() / slave::kMinStepsPerPeriod : 1e-5;
  control::StageCommand cmd;
  cmd.hold = false;
  cmd.p_ST_ref = afm.reading().p_ST;
  for (double t = 0.0; t < 0.02; t += h) {  // 3 nm down in 20 ms
    cmd.p_ST_ref.z() -= 1.5e-7 * h;
    afm.command(cmd);
    afm.step(h);
  }
  double dx = 20e-6 * h;
  const double x0 = cmd.p_ST_ref.x();
  for (auto _ : st) {
    cmd.p_ST_ref.x() += dx;
    if (cmd.p_ST_ref.x() > x0 + 1e-6 || cmd.p_ST_ref.x() < x0) dx = -dx;
    afm.command(cmd);
    benchmark::DoNotOptimize(afm.step(h).flags);
  }
}

void BM_SimulatedAfmSubstep(benchmark::State& st) { slide_in_contact(st, false); }
BENCHMARK(BM_SimulatedAfmSubstep)->Arg(1024)->Arg(4096);

void BM_SimulatedAfmSubstepFlexuralMode(benchmark::State& st) { slide_in_contact(st, true); }
BENCHMARK(BM_SimulatedAfmSubstepFlexuralMode)->Arg(1024);

}  // namespace
