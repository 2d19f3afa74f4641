#include "telenano/slave/substep_bench.hpp"

#include "bench_scene.hpp"
#include "telenano/surface/sampling.hpp"

namespace telenano::slave {
namespace {

constexpr double kStartX = 0.2e-6, kStartY = 1e-6;  // [m]

SimulatedAfmParameters scene_parameters(const surface::HeightMap& map) {
  SimulatedAfmParameters p;
  p.substeps = 1;
  const double z0 = surface::sample_bicubic(map, kStartX, kStartY).z;
  p.stage.coarse.position = Vec3(kStartX, kStartY, z0 + 1e-9);
  return p;
}

}  // namespace

SlidingSubstepBench::SlidingSubstepBench(std::size_t map_pixels)
    : map_(bench_steps_map(map_pixels)), afm_(scene_parameters(map_), map_) {
  cmd_.hold = false;
  cmd_.p_ST_ref = afm_.reading().p_ST;
  // Press into contact (~2 nm below the surface).
  for (int i = 0; i < 2000; ++i) {
    cmd_.p_ST_ref.z() -= 1.5e-12;
    afm_.command(cmd_);
    afm_.step(kSubstep);
  }
  start_ = cmd_.p_ST_ref;
}

std::uint32_t SlidingSubstepBench::substep(std::size_t i) noexcept {
  const std::size_t k = i % (2 * kLineSubsteps);
  const double s =
      static_cast<double>(k < kLineSubsteps ? k : 2 * kLineSubsteps - k) / static_cast<double>(kLineSubsteps);
  cmd_.p_ST_ref = start_ + Vec3(1e-6 * s, 0.0, 0.0);
  afm_.command(cmd_);
  return afm_.step(kSubstep).flags;
}

}  // namespace telenano::slave
