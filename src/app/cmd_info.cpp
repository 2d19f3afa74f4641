// `telenano info SURFACE [--json]`: what a scan file (or a synthetic
// surface spec) holds, with SI real sizes and z ranges as Gwyddion gives them.
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "telenano/surface/load_surface.hpp"
#include "telenano/surface/units.hpp"

namespace telenano::app {
namespace {

struct InfoOptions {
  std::string spec;
  bool json = false;
};

void run_info(const InfoOptions& o) {
  const surface::SurfaceFile f = surface::load_surface(o.spec);
  // Titles and units come from files of any encoding; JSON needs UTF-8.
  using surface::sanitize_text;
  if (o.json) {
    nlohmann::json doc;
    doc["format"] = f.format;
    doc["channels"] = nlohmann::json::array();
    for (const auto& c : f.channels) {
      const auto [zmin, zmax] = c.z_range();
      doc["channels"].push_back({{"id", c.id},
                                 {"title", sanitize_text(c.title)},
                                 {"xres", c.xres},
                                 {"yres", c.yres},
                                 {"xreal", c.xreal},
                                 {"yreal", c.yreal},
                                 {"xy_unit", sanitize_text(c.xy_unit)},
                                 {"z_unit", sanitize_text(c.z_unit)},
                                 {"zmin", zmin},
                                 {"zmax", zmax}});
    }
    print_json(doc);
    return;
  }
  std::cout << fmt::format("{}: format {}, {} channel(s)\n", o.spec, f.format, f.channels.size());
  for (const auto& c : f.channels) {
    const auto [zmin, zmax] = c.z_range();
    std::cout << fmt::format("  {}: {:<24} {} x {} px, {:.6g} x {:.6g} {}, z {:.6g} .. {:.6g} {}\n", c.id,
                             sanitize_text(c.title), c.xres, c.yres, c.xreal, c.yreal, sanitize_text(c.xy_unit), zmin,
                             zmax, sanitize_text(c.z_unit));
  }
}

const RegisterCommand kInfo("info", [](CLI::App& parent) {
  auto opts = std::make_shared<InfoOptions>();
  auto* cmd = parent.add_subcommand(
      "info",
      "Show the channels of a scan (gwy, gsf, NanoScope, sxm, ASCII, PNG, or any format via gwyddion) "
      "or of a synthetic:NAME surface");
  cmd->add_option("surface", opts->spec, "File path[,key=value...] or synthetic:NAME[,key=value...]")->required();
  cmd->add_flag("--json", opts->json, "Print JSON: format, channels with id, title, sizes [SI], units, z range");
  cmd->callback([opts] { run_info(*opts); });
});

}  // namespace
}  // namespace telenano::app
