// `telenano bench objects [--json]`: the objects' speed figures.
// detect_ms_4096: median wall time of detect_particles on a generated
// 4096^2 scan of about 1000 particles with noise (objects/detect_bench.hpp);
// goal <= 1000 ms. Baseline of the same run: level_ms_4096, the plane
// levelling alone on the same scan.
// step_ns_0, step_ns_100, step_ns_10000: one simulated-AFM substep while the
// tip pushes a 25 nm gold sphere (slave/object_push_bench.hpp) among 0, 100
// and 10,000 other spheres spread over the scan ("0": the pushed sphere
// alone, the baseline). Goal: step_ns_10000 <= 2 x step_ns_0 in the same run
// (the grid keeps the object query local).
// chain_push_us: one ObjectWorld::push_by of a 500 nm, 30 nm nanotube of ten
// elastic segments, pushed 1 nm at 0.4 L from its centre (the chain's
// solve); baseline rod_push_us, the same push of the rigid rod.
// Each part below adds its figures; a new part adds keys without touching the others.
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bench_util.hpp"
#include "command.hpp"
#include "telenano/objects/detect.hpp"
#include "telenano/objects/detect_bench.hpp"
#include "telenano/objects/object_world.hpp"
#include "telenano/slave/object_push_bench.hpp"
#include "telenano/surface/processing.hpp"

namespace telenano::app {
namespace {

// One figure: its JSON key, its value and a line for the text output.
struct ObjectsFigure {
  std::string key;
  double value = 0.0;
  std::string what;  // unit and meaning
};

void detect_figures(std::vector<ObjectsFigure>& out) {
  const objects::ImagedScan scan = objects::make_detect_bench_scan(4096, 1);
  std::size_t found = 0;
  const double detect_s = median_seconds(
      [&] {
        const objects::Detection d = objects::detect_particles(scan.map, {}, "bench");
        found = d.particles.size();
        do_not_optimize(found);
      },
      5);
  const double level_s = median_seconds(
      [&] {
        surface::HeightMap m = scan.map;
        do_not_optimize(surface::level_plane(m).a);
      },
      5);
  out.push_back(
      {"detect_ms_4096", detect_s * 1e3,
       fmt::format("ms  detect on 4096^2, {} of {} particles found (goal <= 1000 ms)", found, scan.particles.size())});
  out.push_back({"level_ms_4096", level_s * 1e3, "ms  baseline: plane levelling alone, same scan"});
}

// Median time of one substep [ns] over 9 batches of 50,000 substeps (0.1 um
// of push each, 0.9 um in all).
double push_substep_ns(std::size_t others) {
  slave::ObjectPushBench bench(others);
  return median_ns_per_call([&](std::size_t) { do_not_optimize(bench.substep()); }, 50000, 9);
}

void push_figures(std::vector<ObjectsFigure>& out) {
  out.push_back({"step_ns_0", push_substep_ns(0), "ns  one substep pushing a 25 nm sphere, alone (baseline)"});
  out.push_back({"step_ns_100", push_substep_ns(100), "ns  ... among 100 other spheres"});
  out.push_back(
      {"step_ns_10000", push_substep_ns(10000), "ns  ... among 10,000 other spheres (goal <= 2 x step_ns_0)"});
}

// Median time of one 1 nm push [us] of the 500 nm tube at 0.4 L, over 7
// runs of 100 pushes from rest; segment = rod_segment_length (0: rigid).
double tube_push_us(double segment) {
  const surface::HeightMap map = surface::make_height_map(200, 200, 2e-6, 2e-6);
  objects::Scene scene;
  scene.rods.push_back(objects::Rod{Vec3(0.75e-6, 1e-6, 0.0), Vec3(1.25e-6, 1e-6, 0.0), 15e-9, "cnt"});
  objects::rest_on(scene, map, "bench");
  objects::ObjectWorldParameters p;
  p.rod_segment_length = segment;
  constexpr int kPushes = 100;
  const double s = median_seconds(
      [&] {
        objects::ObjectWorld w(scene, map, p);
        for (int i = 0; i < kPushes; ++i) {
          const Vec3 tip(1.2e-6, 1e-6 - 45e-9 + 1e-9 * i, 15e-9);
          const objects::ObjectContact c = w.contact_near(tip);
          if (c.object != objects::kNoObject)
            do_not_optimize(w.push_by(c.object, Vec3(0.0, 1e-3, 0.0), tip, 1e-9).moved);
        }
      },
      7);
  return s / kPushes * 1e6;
}

void chain_figures(std::vector<ObjectsFigure>& out) {
  out.push_back({"chain_push_us", tube_push_us(50e-9), "us  one 1 nm push of a 500 nm tube of 10 elastic segments"});
  out.push_back({"rod_push_us", tube_push_us(0.0), "us  baseline: the same push of the rigid rod"});
}

// The parts of the bench, in order.
const std::vector<std::function<void(std::vector<ObjectsFigure>&)>>& objects_bench_parts() {
  static const std::vector<std::function<void(std::vector<ObjectsFigure>&)>> parts = {detect_figures, push_figures,
                                                                                      chain_figures};
  return parts;
}

void run_objects_bench(bool json) {
  std::vector<ObjectsFigure> figures;
  for (const auto& part : objects_bench_parts()) part(figures);
  if (json) {
    nlohmann::json doc = nlohmann::json::object();
    for (const auto& f : figures) doc[f.key] = f.value;
    print_json(doc);
    return;
  }
  std::cout << "objects: particle detection and pushing\n";
  for (const auto& f : figures) std::cout << fmt::format("  {:<16} {:10.1f} {}\n", f.key, f.value, f.what);
}

const RegisterBench kObjectsBench(
    "objects", "Particle detection on a 4096^2 scan; a substep pushing a sphere among 0, 100, 10,000 objects",
    "detect_ms_4096, level_ms_4096, step_ns_0, step_ns_100, step_ns_10000, chain_push_us, rod_push_us",
    run_objects_bench);

}  // namespace
}  // namespace telenano::app
