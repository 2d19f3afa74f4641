#include "telenano/viewer/surface_source.hpp"

#include <charconv>
#include <string>

#include <fmt/format.h>

#include "telenano/core/error.hpp"
#include "telenano/surface/load_surface.hpp"
#include "telenano/surface/processing.hpp"
#include "telenano/viewer/display_frame.hpp"

namespace telenano::viewer {

Levelling levelling_by_name(std::string_view name) {
  if (name == "none") return Levelling::kNone;
  if (name == "plane") return Levelling::kPlane;
  if (name == "lines") return Levelling::kLines;
  throw InvalidParameter("--level", name, "must be none, plane or lines");
}

std::string_view levelling_name(Levelling l) noexcept {
  switch (l) {
    case Levelling::kPlane: return "plane";
    case Levelling::kLines: return "lines";
    case Levelling::kNone: break;
  }
  return "none";
}

surface::HeightMap load_display_surface(std::string_view spec, int channel, Levelling levelling,
                                        std::size_t* non_finite_replaced) {
  surface::SurfaceFile file = surface::load_surface(spec);
  if (file.channels.empty()) throw FormatError(std::string(spec), file.format, "no channel to show");
  surface::HeightMap map;
  if (channel < 0) {
    map = std::move(file.channels.front());
  } else {
    try {
      map = file.channel(channel);
    } catch (const InvalidParameter&) {
      std::string ids;
      for (const auto& c : file.channels) ids += fmt::format("{}{} ({})", ids.empty() ? "" : ", ", c.id, c.title);
      throw InvalidParameter("--channel", channel, fmt::format("{} has no such channel; it has {}", spec, ids));
    }
  }
  if (non_finite_replaced != nullptr) {
    *non_finite_replaced = 0;
    // The reader's count; a file may carry the key from an earlier write, so
    // a value that is not a number is taken as no count rather than an error.
    for (const auto& [key, value] : map.metadata) {
      if (key != "telenano:non_finite_replaced") continue;
      std::size_t n = 0;
      const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
      if (ec == std::errc() && end == value.data() + value.size()) *non_finite_replaced = n;
    }
  }
  try {
    check_displayable(map, "surface");
  } catch (const InvalidParameter& e) {
    throw Error(fmt::format("{}: cannot be shown: {}", spec, e.what()));
  }
  if (levelling == Levelling::kPlane) surface::level_plane(map);
  if (levelling == Levelling::kLines) surface::flatten_lines(map);
  if (levelling != Levelling::kNone) check_displayable(map, "surface (levelled)");
  return map;
}

}  // namespace telenano::viewer
