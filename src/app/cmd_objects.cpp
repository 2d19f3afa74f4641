// `telenano objects SUBCOMMAND`: the nano-objects on a scan (docs/objects.md).
//   objects detect SCAN [--channel ID] [--level plane|lines|none] [--min-height H] [--json]
//                       [--out scene.toml] [--material NAME] [--substrate-out substrate.gsf]
// finds the particles of a scan (objects/detect.hpp) and can write them as a
// scene file and the scan without them as the substrate they rest on.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "telenano/core/error.hpp"
#include "telenano/objects/detect.hpp"
#include "telenano/objects/detect_report.hpp"
#include "telenano/objects/scene_file.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "telenano/viewer/surface_source.hpp"

namespace telenano::app {
namespace {

struct DetectCliOptions {
  std::string scan;
  int channel = -1;
  std::string level = "plane";
  double min_height = 0.0;
  bool min_height_given = false;
  bool json = false;
  std::string out;
  std::string material = "gold";
  std::string substrate_out;
};

void print_detection_table(const DetectCliOptions& o, const objects::Detection& d) {
  const auto& ps = d.particles;
  std::string why = "given";
  if (!o.min_height_given)
    why = d.min_height > objects::kAutoMinHeightSigmas * d.noise_sigma * (1.0 + 1e-9)
              ? "1 % of the height range: the scan has next to no noise"
              : fmt::format("{:g} x sigma", objects::kAutoMinHeightSigmas);
  std::cout << fmt::format("{}: {} particle(s); levelling {}, min height {:.3g} nm ({}), noise sigma {:.3g} nm\n",
                           o.scan, ps.size(), o.level, d.min_height * 1e9, why, d.noise_sigma * 1e9);
  if (!ps.empty())
    std::cout << fmt::format("{:>5} {:>11} {:>11} {:>12} {:>12} {:>12} {:>11}\n", "id", "x [nm]", "y [nm]",
                             "radius [nm]", "height [nm]", "base z [nm]", "width [nm]");
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto& p = ps[i];
    std::cout << fmt::format("{:>5} {:>11.2f} {:>11.2f} {:>12.3f} {:>12.3f} {:>12.3f} {:>11.2f}\n", i + 1, p.x * 1e9,
                             p.y * 1e9, p.radius * 1e9, p.height * 1e9, p.base_z * 1e9, p.width * 1e9);
  }
  if (ps.empty()) {
    std::cout << "no particle found\n";
    return;
  }
  std::vector<double> r;
  for (const auto& p : ps) r.push_back(p.radius);
  std::sort(r.begin(), r.end());
  std::cout << fmt::format("{} particle(s), radius {:.3g} .. {:.3g} nm (median {:.3g} nm)\n", ps.size(),
                           r.front() * 1e9, r.back() * 1e9, r[r.size() / 2] * 1e9);
}

void run_detect(const DetectCliOptions& o) {
  if (o.min_height_given && !(std::isfinite(o.min_height) && o.min_height > 0.0))
    throw InvalidParameter("--min-height", o.min_height, "must be finite and > 0 [m]");
  objects::DetectOptions opts;
  opts.levelling = objects::detect_levelling_by_name(o.level);
  opts.min_height = o.min_height_given ? o.min_height : 0.0;
  std::size_t replaced = 0;
  surface::HeightMap map = viewer::load_display_surface(o.scan, o.channel, viewer::Levelling::kNone, &replaced);
  if (replaced > 0)
    std::cerr << fmt::format("telenano: warning: {}: {} non-finite samples were replaced by the mean\n", o.scan,
                             replaced);
  const objects::Detection d = objects::detect_particles(std::move(map), opts, o.scan);

  std::vector<std::string> written;
  if (!o.out.empty() || !o.substrate_out.empty()) {
    const surface::HeightMap substrate = objects::fill_substrate(d);
    if (!o.out.empty()) {
      const objects::DetectedScene ds = objects::detected_scene(d, substrate, o.material);
      for (const auto& note : ds.notes) written.push_back(note);
      objects::write_scene(o.out, ds.scene);
      written.push_back(fmt::format("wrote {}: {} sphere(s) of {}", o.out, ds.scene.spheres.size(), o.material));
    }
    if (!o.substrate_out.empty()) {
      surface::write_gsf_file(o.substrate_out, substrate);
      written.push_back(fmt::format("wrote {}: the levelled scan without the particles ({} px filled)", o.substrate_out,
                                    d.fill_pixels.size()));
    }
  }

  if (o.json) {
    print_json(objects::detection_report(d));
    for (const auto& line : written) std::cerr << "telenano: note: " << line << '\n';
    return;
  }
  print_detection_table(o, d);
  for (const auto& line : written) std::cout << line << '\n';
}

void add_detect(CLI::App& objects) {
  auto o = std::make_shared<DetectCliOptions>();
  auto* cmd = objects.add_subcommand(
      "detect", "Find the particles of a scan: levelling, threshold and watershed, apex and height (docs/objects.md)");
  cmd->add_option("scan", o->scan, "Scan: file path[,key=value...] or synthetic:NAME[,key=value...]")->required();
  cmd->add_option("--channel", o->channel, "Channel id in the file (default: the first)");
  cmd->add_option("--level", o->level, "Levelling: plane, lines or none (default plane)");
  auto* mh = cmd->add_option("--min-height", o->min_height,
                             "Ignore grains lower than this above their substrate [m] (default: 6 noise sigmas)");
  cmd->add_flag("--json", o->json, "Print JSON {count, objects: [{id, type, x, y, radius, height, base_z, width}]}");
  cmd->add_option("--out", o->out, "Write the particles as a scene file (TOML) resting on --substrate-out");
  cmd->add_option("--material", o->material, "Material of the written spheres (default gold)");
  cmd->add_option("--substrate-out", o->substrate_out, "Write the levelled scan without the particles (.gsf)");
  cmd->callback([o, mh] {
    o->min_height_given = mh->count() > 0;
    run_detect(*o);
  });
}

const RegisterCommand kObjectsCommand("objects", [](CLI::App& parent) {
  auto* cmd = parent.add_subcommand("objects", "Nano-objects on a scan: detect the particles (docs/objects.md)");
  cmd->require_subcommand(1, 1);
  add_detect(*cmd);
});

}  // namespace
}  // namespace telenano::app
