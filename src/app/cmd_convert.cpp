// `telenano convert IN OUT [--channel ID] [--level plane|lines]`: reads any
// supported surface and writes .gwy (every channel, or the chosen one) or
// .gsf (one channel), so that it opens in Gwyddion.
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "telenano/core/error.hpp"
#include "telenano/surface/load_surface.hpp"
#include "telenano/surface/processing.hpp"
#include "telenano/surface/write_gsf.hpp"
#include "telenano/surface/write_gwy.hpp"

namespace telenano::app {
namespace {

struct ConvertOptions {
  std::string in;
  std::string out;
  int channel = -1;
  std::string level = "none";
};

bool ends_with_ci(std::string_view s, std::string_view ext) {
  if (s.size() < ext.size()) return false;
  for (std::size_t i = 0; i < ext.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(s[s.size() - ext.size() + i])) != ext[i]) return false;
  }
  return true;
}

void run_convert(const ConvertOptions& o) {
  const bool gwy = ends_with_ci(o.out, ".gwy");
  if (!gwy && !ends_with_ci(o.out, ".gsf")) {
    throw InvalidParameter("OUT", o.out, "the output must end in .gwy or .gsf");
  }
  surface::SurfaceFile f = surface::load_surface(o.in);
  std::vector<surface::HeightMap> chosen;
  if (o.channel >= 0) {
    chosen.push_back(f.channel(o.channel));
  } else if (gwy) {
    chosen = std::move(f.channels);
  } else {
    if (f.channels.size() > 1) {
      std::cerr << fmt::format(
          "telenano: note: {} has {} channels; writing channel {} ('{}') (choose with --channel)\n", o.in,
          f.channels.size(), f.channels.front().id, f.channels.front().title);
    }
    chosen.push_back(std::move(f.channels.front()));
  }
  for (auto& m : chosen) {
    if (o.level == "plane") {
      surface::level_plane(m);
    } else if (o.level == "lines") {
      surface::flatten_lines(m);
    } else if (o.level != "none") {
      throw InvalidParameter("--level", o.level, "must be plane, lines or none");
    }
  }
  if (gwy) {
    surface::write_gwy_file(o.out, chosen);
  } else {
    surface::write_gsf_file(o.out, chosen.front());
  }
}

const RegisterCommand kConvert("convert", [](CLI::App& parent) {
  auto opts = std::make_shared<ConvertOptions>();
  auto* cmd = parent.add_subcommand("convert", "Convert a scan (or synthetic surface) to .gwy or .gsf for Gwyddion");
  cmd->add_option("in", opts->in, "Input file path[,key=value...] or synthetic:NAME[,...]")->required();
  cmd->add_option("out", opts->out, "Output file, .gwy (all channels) or .gsf (one channel)")->required();
  cmd->add_option("--channel", opts->channel, "Channel id to write (default: all for .gwy, the first for .gsf)");
  cmd->add_option("--level", opts->level,
                  "Levelling before writing: none, plane (least-squares plane), lines (row medians)");
  cmd->callback([opts] { run_convert(*opts); });
});

}  // namespace
}  // namespace telenano::app
