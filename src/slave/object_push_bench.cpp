#include "telenano/slave/object_push_bench.hpp"

#include <cmath>
#include <random>

#include "telenano/surface/synthetic.hpp"

namespace telenano::slave {
namespace {

constexpr double kScan = 4e-6;             // square scan side [m]
constexpr double kLaneY = 2e-6;            // the push's line [m]
constexpr double kPushedX = 0.6e-6;        // the sphere's start [m]
constexpr double kApexClearance = 2e-9;    // tip apex above the substrate [m]
constexpr double kTipRadius = 30e-9;       // the paper's tip [m]
constexpr double kOtherRadius = 10e-9;     // [m]
constexpr double kLaneHalfWidth = 200e-9;  // kept free of others [m]

objects::Scene push_scene(std::size_t others, const surface::HeightMap& map) {
  objects::Scene s;
  objects::Sphere pushed;
  pushed.centre_S = Vec3(kPushedX, kLaneY, 0.0);
  pushed.radius = ObjectPushBench::kPushedRadius;
  pushed.material = "gold";
  s.spheres.push_back(pushed);
  // A jittered square lattice over the scan outside the lane (fixed seed).
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(others) * 1.12)));
  const double pitch = kScan / static_cast<double>(side + 1);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2 * pitch, 0.2 * pitch);
  for (std::size_t r = 0; r < side && s.spheres.size() <= others; ++r) {
    for (std::size_t c = 0; c < side && s.spheres.size() <= others; ++c) {
      const double x = pitch * static_cast<double>(c + 1) + jitter(rng);
      const double y = pitch * static_cast<double>(r + 1) + jitter(rng);
      if (std::abs(y - kLaneY) < kLaneHalfWidth) continue;
      objects::Sphere o;
      o.centre_S = Vec3(x, y, 0.0);
      o.radius = kOtherRadius;
      o.material = "gold";
      s.spheres.push_back(o);
    }
  }
  objects::rest_on(s, map, "bench");
  return s;
}

SimulatedAfmParameters push_parameters() {
  SimulatedAfmParameters p;
  p.substeps = 1;
  p.interaction.contact.radius = kTipRadius;
  // Start the tip's side 1 nm from the sphere's, the apex above the substrate.
  const double R = ObjectPushBench::kPushedRadius;
  const double dz = kTipRadius + kApexClearance - R;  // tip centre above the sphere's [m]
  const double dx = std::sqrt((R + kTipRadius + 1e-9) * (R + kTipRadius + 1e-9) - dz * dz);
  p.stage.coarse.position = Vec3(kPushedX - dx, kLaneY, kApexClearance);
  return p;
}

}  // namespace

ObjectPushBench::ObjectPushBench(std::size_t others)
    : map_(surface::make_height_map(256, 256, kScan, kScan)),
      world_(push_scene(others, map_), map_, objects::ObjectWorldParameters{}),
      afm_(push_parameters(), map_) {
  afm_.attach_objects(&world_);
  cmd_.hold = false;
  cmd_.p_ST_ref = afm_.reading().p_ST;
  // Advance until the sphere has moved a few nm.
  const double x0 = world_.object(0).end0_S.x();
  for (int i = 0; i < 200000 && world_.object(0).end0_S.x() - x0 < 3e-9; ++i) (void)substep();
}

std::uint32_t ObjectPushBench::substep() noexcept {
  cmd_.p_ST_ref.x() += kAdvance;
  afm_.command(cmd_);
  return afm_.step(kSubstep).flags;
}

}  // namespace telenano::slave
