// `telenano bench objects [--json]`: the objects module's speed figures.
// detect_ms_4096: median wall time of detect_particles on a generated
// 4096^2 scan of about 1000 particles with noise (objects/detect_bench.hpp);
// goal <= 1000 ms. Baseline of the same run: level_ms_4096, the plane
// levelling alone on the same scan. Each part below adds its figures; a new
// part adds keys without touching the others.
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bench_util.hpp"
#include "command.hpp"
#include "telenano/objects/detect.hpp"
#include "telenano/objects/detect_bench.hpp"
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

// The parts of the bench, in order.
const std::vector<std::function<void(std::vector<ObjectsFigure>&)>>& objects_bench_parts() {
  static const std::vector<std::function<void(std::vector<ObjectsFigure>&)>> parts = {detect_figures};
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
  std::cout << "objects: particle detection\n";
  for (const auto& f : figures) std::cout << fmt::format("  {:<16} {:10.1f} {}\n", f.key, f.value, f.what);
}

const RegisterBench kObjectsBench("objects", "Particle detection on a generated 4096^2 scan of ~1000 particles",
                                  "detect_ms_4096, level_ms_4096", run_objects_bench);

}  // namespace
}  // namespace telenano::app
